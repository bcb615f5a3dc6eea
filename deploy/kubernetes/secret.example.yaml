# AN EXAMPLE ONLY: the keys the Deployment reads, with placeholder values. Not part of
# kustomization.yaml, so `kubectl apply -k` never overwrites the real Secret with it.
# Create the real one from your own values, e.g.
#   kubectl create secret generic gripmap \
#     --from-literal=database-url='postgres://gripmap:PASSWORD@postgres:5432/gripmap' \
#     --from-literal=bootstrap-admin-token="gm_$(openssl rand -hex 32)"
# The placeholders are deliberately unusable: gripmap refuses to start with a
# bootstrap admin token shorter than 32 characters.
apiVersion: v1
kind: Secret
metadata:
  name: gripmap
  labels:
    app.kubernetes.io/name: gripmap
type: Opaque
stringData:
  # The library's PostgreSQL (gripmap is built without TLS: reach the database over
  # the cluster network or a TLS sidecar).
  database-url: "postgres://gripmap:CHANGE-ME@postgres:5432/gripmap"
  # An admin token for a fresh library (at least 32 characters); once it has an
  # admin, add the team's tokens with `gripmap token add` and revoke this one.
  bootstrap-admin-token: "CHANGE-ME"
