# gripmap on Kubernetes: replicas of the Dockerfile's image sharing one PostgreSQL
# (the set-up library); everything else a replica holds is per request, so any
# replica answers any request. The database URL and the bootstrap admin token come
# from the Secret `gripmap` (secret.example.yaml shows its keys).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: gripmap
  labels:
    app.kubernetes.io/name: gripmap
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: gripmap
  strategy:
    type: RollingUpdate
    rollingUpdate:
      # A rollout never drops below the replicas asked for.
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: gripmap
    spec:
      # More than GRIPMAP_SHUTDOWN_GRACE_MS, so SIGTERM's drain finishes before SIGKILL.
      terminationGracePeriodSeconds: 35
      automountServiceAccountToken: false
      securityContext:
        # The Dockerfile's `USER 10001`.
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: gripmap
          # Build and push the repository's Dockerfile; this name is a placeholder.
          image: registry.example.com/gripmap:0.1.0
          args: ["serve", "--trust-proxy"]
          ports:
            - name: http
              containerPort: 8080
          env:
            - name: GRIPMAP_ADDR
              value: "0.0.0.0:8080"
            - name: GRIPMAP_DATABASE_URL
              valueFrom:
                secretKeyRef:
                  name: gripmap
                  key: database-url
            # Hashed into the library at start while it has no admin (a fresh
            # cluster); once an admin exists it is ignored.
            - name: GRIPMAP_BOOTSTRAP_ADMIN_TOKEN
              valueFrom:
                secretKeyRef:
                  name: gripmap
                  key: bootstrap-admin-token
            # One compute thread per CPU of the limit, said rather than left to the
            # default (std's available_parallelism, which reads the cgroup's quota
            # only where the runtime exposes it).
            - name: GRIPMAP_THREADS
              value: "2"
            - name: GRIPMAP_LOG_FORMAT
              value: json
            - name: GRIPMAP_SHUTDOWN_GRACE_MS
              value: "30000"
          # /healthz answers from the async workers without touching the compute pool
          # or the database, so a busy replica is not restarted for being busy.
          readinessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          resources:
            # The HorizontalPodAutoscaler's CPU utilisation is relative to this request.
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 1Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
