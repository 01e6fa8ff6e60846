apiVersion: v1
kind: Namespace
metadata:
  name: greenwave
  labels:
    app.kubernetes.io/part-of: greenwave
