# kubectl apply -k deploy/k8s
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: greenwave
resources:
  - namespace.yaml
  - secret.yaml
  - learner-service.yaml
  - learner-statefulset.yaml
  - worker-deployment.yaml
# Point at the image you pushed: set newName (REGISTRY/greenwave) and newTag.
images:
  - name: greenwave
    newName: greenwave
    newTag: latest
# TLS between workers and the learner (see components/tls/kustomization.yaml):
# components:
#   - components/tls
