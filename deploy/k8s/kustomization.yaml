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
# Point at the image you pushed:
#   cd deploy/k8s && kustomize edit set image greenwave=REGISTRY/greenwave:TAG
images:
  - name: greenwave
    newTag: latest
