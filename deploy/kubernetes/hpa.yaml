# Scales the Deployment on CPU (the solves are CPU-bound; a replica's pool is one
# thread per CPU of its limit). Never fewer than two replicas, so losing one pod
# keeps the service up.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: gripmap
  labels:
    app.kubernetes.io/name: gripmap
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: gripmap
  minReplicas: 2
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
