# M-DART: render a scene in N tiles as a Kubernetes Indexed Job
# (docs/partial-renders.md).  UNTESTED: written against the batch/v1 Job
# API (Indexed completion mode, Kubernetes >= 1.24); edit the image, the
# volume claim, N (completions), the scene and the render options.
#
#   kubectl apply -f docs/kubernetes-render-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/mdart-render
#   # then, where the volume is mounted:
#   mdart merge -o /render/picture.png /render/parts/tile_*.mdpart
apiVersion: batch/v1
kind: Job
metadata:
  name: mdart-render
spec:
  completionMode: Indexed
  completions: 8          # N: the number of tiles (must match TILES below)
  parallelism: 8          # how many pods run at once
  backoffLimit: 4
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: mdart
          image: registry.example.com/mdart:0.1.0   # an image with mdart on PATH
          env:
            - name: TILES
              value: "8"
          command: ["/bin/sh", "-c"]
          args:
            - >-
              mkdir -p /render/parts &&
              exec mdart render /render/scene.mdart --spp 256 --quiet
              --threads 4
              --tile "${JOB_COMPLETION_INDEX}/${TILES}"
              -o "/render/parts/tile_${JOB_COMPLETION_INDEX}.mdpart"
          resources:
            requests:
              cpu: "4"
              memory: 1Gi
            limits:
              cpu: "4"
              memory: 2Gi
          volumeMounts:
            - name: render
              mountPath: /render
      volumes:
        - name: render
          persistentVolumeClaim:
            claimName: mdart-render   # a ReadWriteMany claim holding scene.mdart
