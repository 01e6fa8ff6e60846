# The learner: one replica, since it alone holds the replay buffer, the
# networks and the gamma schedule. Its state directory is a PersistentVolume,
# so a rescheduled or restarted learner resumes from its last checkpoint.
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: greenwave-learner
  namespace: greenwave
  labels:
    app.kubernetes.io/name: greenwave-learner
    app.kubernetes.io/component: learner
    app.kubernetes.io/part-of: greenwave
spec:
  replicas: 1
  serviceName: greenwave-learner
  selector:
    matchLabels:
      app.kubernetes.io/name: greenwave-learner
  template:
    metadata:
      labels:
        app.kubernetes.io/name: greenwave-learner
        app.kubernetes.io/component: learner
        app.kubernetes.io/part-of: greenwave
    spec:
      # The learner flushes its store on SIGTERM; give it time to finish.
      terminationGracePeriodSeconds: 60
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        # Makes the state volume writable by the image's greenwave user.
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        - name: check-token
          image: greenwave:latest
          imagePullPolicy: IfNotPresent
          # A learner must never accept workers on the published placeholder.
          command:
            - /bin/sh
            - -c
            - >-
              if [ -z "$GREENWAVE_TOKEN" ] || [ "$GREENWAVE_TOKEN" = "REPLACE-ME-greenwave-placeholder-token" ]; then
              echo "secret greenwave-token still holds the placeholder; set a real token (deploy/k8s/secret.yaml)" >&2;
              exit 1; fi
          env:
            - name: GREENWAVE_TOKEN
              valueFrom:
                secretKeyRef:
                  name: greenwave-token
                  key: token
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          resources:
            requests:
              cpu: 10m
              memory: 16Mi
            limits:
              cpu: 100m
              memory: 32Mi
      containers:
        - name: learner
          image: greenwave:latest
          imagePullPolicy: IfNotPresent
          args:
            - learner
            - --scenario
            - network-a
            - --algo
            - ddpg
            - --listen
            - 0.0.0.0:50051
            - --state-dir
            - /var/lib/greenwave
            - --metrics-listen
            - 0.0.0.0:9090
          env:
            - name: GREENWAVE_TOKEN
              valueFrom:
                secretKeyRef:
                  name: greenwave-token
                  key: token
            - name: GREENWAVE_CACHE
              value: /var/cache/greenwave
            - name: RUST_LOG
              value: info
          ports:
            - name: grpc
              containerPort: 50051
              protocol: TCP
            - name: metrics
              containerPort: 9090
              protocol: TCP
          # Native gRPC probes call grpc.health.v1.Health/Check on the
          # overall service (""), which the learner reports as SERVING once
          # it listens; health checks need no token.
          startupProbe:
            grpc:
              port: 50051
            periodSeconds: 5
            # Resuming a large replay buffer may take a while.
            failureThreshold: 60
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 10
            timeoutSeconds: 5
            failureThreshold: 3
          livenessProbe:
            grpc:
              port: 50051
            periodSeconds: 20
            timeoutSeconds: 5
            failureThreshold: 6
          resources:
            # Training runs continuously on the CPU (candle, no GPU needed);
            # the replay buffer lives in memory and in sled's page cache.
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "4"
              memory: 8Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: state
              mountPath: /var/lib/greenwave
            - name: cache
              mountPath: /var/cache/greenwave
            - name: tmp
              mountPath: /tmp
      volumes:
        # Built-in scenarios are extracted here on start; cheap to redo.
        - name: cache
          emptyDir:
            sizeLimit: 1Gi
        - name: tmp
          emptyDir:
            sizeLimit: 1Gi
  volumeClaimTemplates:
    - metadata:
        name: state
        labels:
          app.kubernetes.io/name: greenwave-learner
          app.kubernetes.io/part-of: greenwave
      spec:
        accessModes: ["ReadWriteOnce"]
        resources:
          requests:
            storage: 10Gi
