# Workers and `greenwave status` reach the learner at
# http://greenwave-learner:50051 (greenwave-learner.greenwave.svc from
# other namespaces); Prometheus scrapes the metrics port.
apiVersion: v1
kind: Service
metadata:
  name: greenwave-learner
  namespace: greenwave
  labels:
    app.kubernetes.io/name: greenwave-learner
    app.kubernetes.io/part-of: greenwave
  annotations:
    prometheus.io/scrape: "true"
    prometheus.io/port: "9090"
    prometheus.io/path: /metrics
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: greenwave-learner
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
    - name: metrics
      port: 9090
      targetPort: metrics
      protocol: TCP
      appProtocol: http
