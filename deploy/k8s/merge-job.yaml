# deploy/k8s/merge-job.yaml — after vkshade-shards has completed, puts the 4 shards together in
# place (they shared /data/frames): capture.json of the whole capture. Rerunnable: a merge that
# was stopped is simply run again.
apiVersion: batch/v1
kind: Job
metadata:
  name: vkshade-merge
spec:
  backoffLimit: 2
  podFailurePolicy:
    rules:
      - action: FailJob     # exit code 2: the shards are not one finished capture
        onExitCodes:
          containerName: vkshade
          operator: In
          values: [2]
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: vkshade
          image: registry.example.com/vkshade:latest
          command: ["vkshade", "merge", "--out", "/data/frames", "/data/frames"]
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "1", memory: 512Mi}
          volumeMounts:
            - {name: frames, mountPath: /data}
      volumes:
        - name: frames
          persistentVolumeClaim: {claimName: vkshade-frames}
