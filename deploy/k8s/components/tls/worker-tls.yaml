# Workers dial https:// and trust the CA of Secret greenwave-tls; they get
# only ca.crt, never the learner's key.
- op: test
  path: /spec/template/spec/containers/0/args/1
  value: --learner
- op: replace
  path: /spec/template/spec/containers/0/args/2
  value: https://greenwave-learner:50051
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: --tls-ca
- op: add
  path: /spec/template/spec/containers/0/args/-
  value: /etc/greenwave/tls/ca.crt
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
      items:
        - key: ca.crt
          path: ca.crt
