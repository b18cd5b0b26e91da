# Tiles of one huge image as a Kubernetes Indexed Job: pod i (0-based) draws tile i+1 of
# 32 into the shared volume; plan.txt is made first (an init Job, or one run by hand)
# and mounted read-only, so no pod repeats the first pass. Merge afterwards:
#   stipple merge /data/tiles/tile-*.svg -o /data/mural.svg
apiVersion: batch/v1
kind: Job
metadata:
  name: stipple-mural-tiles
spec:
  completionMode: Indexed
  completions: 32
  parallelism: 8
  backoffLimit: 64            # a failed tile is rerun; its output appears whole or not at all
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: stipple
          image: registry.example.org/stipple:latest
          command: ["/bin/sh", "-c"]
          args:
            - >-
              k=$((JOB_COMPLETION_INDEX + 1));
              stipple /data/mural.tif -n 2000000 --relax 0 --band-rows 2048
              --stream-plan /data/plan.txt --tile "$k/32" --skip-existing
              -o "$(printf '/data/tiles/tile-%05d.svg' "$k")"
          resources:
            requests: {cpu: "2", memory: 1Gi}
            limits: {memory: 1Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: stipple-data}
