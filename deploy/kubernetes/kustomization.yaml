# `kubectl apply -k deploy/kubernetes` applies these; the Secret `gripmap` is created
# apart (see secret.example.yaml), so no placeholder ever reaches the cluster.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
