# The learner serves TLS with the certificate and key of Secret greenwave-tls.
# The kubelet's native gRPC probe speaks plaintext only, so with TLS the
# probes fall back to TCP connects on the same port.
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: --tls-cert
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: /etc/greenwave/tls/tls.crt
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: --tls-key
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: /etc/greenwave/tls/tls.key
- op: add
  path: /spec/template/spec/containers/0/volumeMounts/-
  value:
    name: tls
    mountPath: /etc/greenwave/tls
    readOnly: true
- op: add
  path: /spec/template/spec/volumes/-
  value:
    name: tls
    secret:
      secretName: greenwave-tls
      # Readable by the pod's fsGroup only.
      defaultMode: 0440
      items:
        - key: tls.crt
          path: tls.crt
        - key: tls.key
          path: tls.key
- op: replace
  path: /spec/template/spec/containers/0/startupProbe
  value:
    tcpSocket:
      port: 50051
    periodSeconds: 5
    failureThreshold: 60
- op: replace
  path: /spec/template/spec/containers/0/readinessProbe
  value:
    tcpSocket:
      port: 50051
    periodSeconds: 10
    timeoutSeconds: 5
    failureThreshold: 3
- op: replace
  path: /spec/template/spec/containers/0/livenessProbe
  value:
    tcpSocket:
      port: 50051
    periodSeconds: 20
    timeoutSeconds: 5
    failureThreshold: 6
