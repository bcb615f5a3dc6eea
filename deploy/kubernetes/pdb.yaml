# A node drain evicts at most one replica at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: gripmap
  labels:
    app.kubernetes.io/name: gripmap
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: gripmap
