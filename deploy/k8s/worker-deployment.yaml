# Workers: stateless and interchangeable. `replicas` is the scale knob:
#   kubectl -n greenwave scale deployment/greenwave-worker --replicas=8
# Each one joins the learner, which sends it the run configuration and the
# scenario, so a worker needs nothing but the learner's address and token.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: greenwave-worker
  namespace: greenwave
  labels:
    app.kubernetes.io/name: greenwave-worker
    app.kubernetes.io/component: worker
    app.kubernetes.io/part-of: greenwave
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: greenwave-worker
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 50%
      maxSurge: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: greenwave-worker
        app.kubernetes.io/component: worker
        app.kubernetes.io/part-of: greenwave
    spec:
      # An interrupted episode is simply not reported; no need to wait long.
      terminationGracePeriodSeconds: 10
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      initContainers:
        - name: check-token
          image: greenwave:latest
          imagePullPolicy: IfNotPresent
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
        - name: worker
          image: greenwave:latest
          imagePullPolicy: IfNotPresent
          args:
            - worker
            - --learner
            - http://greenwave-learner:50051
            - --name
            - $(POD_NAME)
          env:
            # The pod name makes the learner's worker table readable.
            - name: POD_NAME
              valueFrom:
                fieldRef:
                  fieldPath: metadata.name
            - name: GREENWAVE_TOKEN
              valueFrom:
                secretKeyRef:
                  name: greenwave-token
                  key: token
            - name: RUST_LOG
              value: info
          resources:
            # A worker runs the agent and the baseline simulation of one
            # episode (built-in engine or two SUMO processes).
            requests:
              cpu: "1"
              memory: 512Mi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            # The scenario the learner sends and SUMO's scratch files.
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            sizeLimit: 1Gi
