# The bearer token every greenwave process presents to the learner
# (GREENWAVE_TOKEN). The value below is a placeholder: the pods refuse to
# start while it is in place (see the check-token init containers).
# Set a real one after `kubectl apply -k deploy/k8s`:
#
#   kubectl -n greenwave create secret generic greenwave-token \
#     --from-literal=token="$(openssl rand -hex 32)" \
#     --dry-run=client -o yaml | kubectl apply -f -
#
# A later `kubectl apply -k` writes the placeholder back; set it again then.
apiVersion: v1
kind: Secret
metadata:
  name: greenwave-token
  namespace: greenwave
  labels:
    app.kubernetes.io/part-of: greenwave
type: Opaque
stringData:
  token: REPLACE-ME-greenwave-placeholder-token
