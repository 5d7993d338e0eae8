# deploy/k8s/shards-job.yaml — an Indexed Job of 4 pods, each rendering one shard of a 240-frame
# capture into the shared volume. vkshade reads its index from JOB_COMPLETION_INDEX
# (--shard auto/4); N is completions. A pod that fails (a lost node, OOM) is rerun with the same
# index and --resume continues its shard; bad input (exit code 2) is never retried: the Job fails.
apiVersion: batch/v1
kind: Job
metadata:
  name: vkshade-shards
spec:
  completions: 4            # N: the shard count, as in --shard auto/4
  parallelism: 4
  completionMode: Indexed   # each pod gets JOB_COMPLETION_INDEX = 0 .. N-1
  backoffLimit: 8
  podFailurePolicy:         # needs restartPolicy: Never
    rules:
      - action: FailJob     # vkshade's exit code 2 is bad input: a retry fails the same way
        onExitCodes:
          containerName: vkshade
          operator: In
          values: [2]
      - action: Ignore      # an evicted or preempted pod is rerun without counting a failure
        onPodConditions:
          - type: DisruptionTarget
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: vkshade
          image: registry.example.com/vkshade:latest   # built from deploy/Containerfile
          command: ["vkshade", "--frames", "240", "--move-light", "--shard", "auto/4",
                    "--resume", "--quiet", "--out", "/data/frames"]
          resources:
            requests: {cpu: "1", memory: 1Gi}
            limits: {cpu: "1", memory: 1Gi}
          volumeMounts:
            - {name: frames, mountPath: /data}
      volumes:
        - name: frames
          persistentVolumeClaim: {claimName: vkshade-frames}
