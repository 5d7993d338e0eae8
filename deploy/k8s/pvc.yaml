# deploy/k8s/pvc.yaml — the volume every shard pod writes its frames into and the merge Job
# reads: ReadWriteMany, so pods on different nodes mount it at once (NFS, CephFS, a cloud file
# share; the cluster's storage class must offer RWX).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: vkshade-frames
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests:
      storage: 10Gi
