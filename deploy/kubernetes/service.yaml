# The replicas behind one cluster address. Put an Ingress (or another proxy that
# *sets* X-Forwarded-For to the client's address) in front: the Deployment runs with
# --trust-proxy, which counts failed authentications against that header's first
# address.
apiVersion: v1
kind: Service
metadata:
  name: gripmap
  labels:
    app.kubernetes.io/name: gripmap
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: gripmap
  ports:
    - name: http
      port: 80
      targetPort: http
