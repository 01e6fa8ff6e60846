# TLS between workers and the learner. Enable it in deploy/k8s/kustomization.yaml
# (`components: [components/tls]`) after creating the Secret it mounts:
#
#   kubectl -n greenwave create secret generic greenwave-tls \
#     --from-file=tls.crt=server.crt --from-file=tls.key=server.key \
#     --from-file=ca.crt=ca.crt
#
# (cert-manager's Certificate Secrets have the same keys.) The server
# certificate must name greenwave-learner and
# greenwave-learner.greenwave.svc, the address the workers dial.
apiVersion: kustomize.config.k8s.io/v1alpha1
kind: Component
patches:
  - path: learner-tls.yaml
    target:
      kind: StatefulSet
      name: greenwave-learner
  - path: worker-tls.yaml
    target:
      kind: Deployment
      name: greenwave-worker
