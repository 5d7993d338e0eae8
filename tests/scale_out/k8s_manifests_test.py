#!/usr/bin/python3
"""Checks deploy/k8s/*.yaml and deploy/Containerfile against what docs/scale-out.md promises.

usage: k8s_manifests_test.py SOURCE_DIR VKSHADE WORK_DIR

No cluster and no container runtime are needed (there are none in CI): the manifests are parsed
(python3-yaml) and their fields checked, docs/scale-out.md must show each manifest as it is, and
the shard pod's command is run with the vkshade binary as a pod would run it (JOB_COMPLETION_INDEX
set, --out moved into WORK_DIR), so its flags and its shard are real. Exit 0 when all holds; 1
with one line per problem otherwise.
"""
import json
import os
import shutil
import subprocess
import sys

import yaml

problems = []


def check(ok, what):
    if not ok:
        problems.append(what)
    return ok


def load(path):
    with open(path, encoding="utf-8") as f:
        docs = list(yaml.safe_load_all(f))
    check(len(docs) == 1, f"{path}: expected one document, found {len(docs)}")
    return docs[0]


def pod_spec(job, name):
    spec = job["spec"]["template"]["spec"]
    check(spec.get("restartPolicy") == "Never",
          f"{name}: podFailurePolicy needs restartPolicy Never, not {spec.get('restartPolicy')}")
    containers = spec["containers"]
    check(len(containers) == 1, f"{name}: expected one container")
    return spec, containers[0]


def check_failure_policy(job, container, name):
    rules = job["spec"].get("podFailurePolicy", {}).get("rules", [])
    fail_on_2 = [r for r in rules if r.get("action") == "FailJob" and
                 r.get("onExitCodes", {}).get("operator") == "In" and
                 r["onExitCodes"].get("values") == [2] and
                 r["onExitCodes"].get("containerName") == container["name"]]
    check(fail_on_2, f"{name}: no podFailurePolicy rule FailJob on exit code In [2]")


def check_resources(container, name):
    resources = container.get("resources", {})
    for kind in ("requests", "limits"):
        for what in ("cpu", "memory"):
            check(what in resources.get(kind, {}), f"{name}: no resources.{kind}.{what}")


def claim_and_mount(spec, container, name):
    volumes = {v["name"]: v for v in spec.get("volumes", [])}
    mounts = container.get("volumeMounts", [])
    check(len(mounts) == 1, f"{name}: expected one volume mount")
    mount = mounts[0]
    claim = volumes.get(mount["name"], {}).get("persistentVolumeClaim", {}).get("claimName")
    check(claim is not None, f"{name}: the mount {mount['name']} is no persistentVolumeClaim")
    return claim, mount["mountPath"]


def flag(command, name):
    return command[command.index(name) + 1] if name in command else None


def run_shard_command(vkshade, command, work, index):
    """Runs the pod's command with --out inside WORK_DIR; returns that folder."""
    out = os.path.join(work, "pod_out")
    shutil.rmtree(out, ignore_errors=True)
    args = list(command[1:])
    args[args.index("--out") + 1] = out
    env = dict(os.environ, JOB_COMPLETION_INDEX=str(index))
    run = subprocess.run([vkshade] + args, env=env, capture_output=True, text=True, timeout=300)
    check(run.returncode == 0, f"the shard pod's command failed: {run.stderr.strip()}")
    return out


def main(source, vkshade, work):
    os.makedirs(work, exist_ok=True)
    k8s = os.path.join(source, "deploy", "k8s")
    with open(os.path.join(source, "docs", "scale-out.md"), encoding="utf-8") as f:
        docs = f.read()
    for name in ("pvc.yaml", "shards-job.yaml", "merge-job.yaml"):
        with open(os.path.join(k8s, name), encoding="utf-8") as f:
            check(f.read() in docs, f"docs/scale-out.md does not show deploy/k8s/{name} as it is")

    pvc = load(os.path.join(k8s, "pvc.yaml"))
    check(pvc["kind"] == "PersistentVolumeClaim", "pvc.yaml: not a PersistentVolumeClaim")
    check(pvc["spec"]["accessModes"] == ["ReadWriteMany"], "pvc.yaml: not ReadWriteMany")

    shards = load(os.path.join(k8s, "shards-job.yaml"))
    spec, container = pod_spec(shards, "shards-job.yaml")
    command = container["command"]
    check(command[0] == "vkshade", "shards-job.yaml: the command is not vkshade")
    shard = flag(command, "--shard")
    check(shard is not None and shard.startswith("auto/"),
          f"shards-job.yaml: --shard is {shard}, not auto/N (JOB_COMPLETION_INDEX)")
    count = int(shard.split("/")[1])
    job = shards["spec"]
    check(job.get("completionMode") == "Indexed", "shards-job.yaml: completionMode is not Indexed")
    check(job.get("completions") == count,
          f"shards-job.yaml: completions {job.get('completions')} is not the shard count {count}")
    check("--resume" in command, "shards-job.yaml: no --resume (a rerun pod would start afresh)")
    check_failure_policy(shards, container, "shards-job.yaml")
    rules = job.get("podFailurePolicy", {}).get("rules", [])
    check(any(r.get("action") == "Ignore" and
              {"type": "DisruptionTarget"} in [dict(type=c.get("type"))
                                               for c in r.get("onPodConditions", [])]
              for r in rules), "shards-job.yaml: disruptions (DisruptionTarget) are not ignored")
    check_resources(container, "shards-job.yaml")
    claim, mount = claim_and_mount(spec, container, "shards-job.yaml")
    check(claim == pvc["metadata"]["name"], f"shards-job.yaml: claims {claim}, not the PVC")
    out = flag(command, "--out")
    check(out.startswith(mount + "/"), f"shards-job.yaml: --out {out} is not on the volume")

    merge = load(os.path.join(k8s, "merge-job.yaml"))
    mspec, mcontainer = pod_spec(merge, "merge-job.yaml")
    mcommand = mcontainer["command"]
    check(mcommand == ["vkshade", "merge", "--out", out, out],
          f"merge-job.yaml: the command {mcommand} does not merge {out} in place")
    check_failure_policy(merge, mcontainer, "merge-job.yaml")
    check_resources(mcontainer, "merge-job.yaml")
    mclaim, mmount = claim_and_mount(mspec, mcontainer, "merge-job.yaml")
    check((mclaim, mmount) == (claim, mount), "merge-job.yaml: mounts another volume or path")

    with open(os.path.join(source, "deploy", "Containerfile"), encoding="utf-8") as f:
        containerfile = f.read()
    check("FROM docker.io/library/debian:12" in containerfile, "Containerfile: not Debian 12")
    check("cmake --install" in containerfile, "Containerfile: vkshade is not cmake --install'ed")
    check("mesa-vulkan-drivers" in containerfile, "Containerfile: no lavapipe in the image")

    if not problems:
        index = count - 1
        folder = run_shard_command(vkshade, command, work, index)
        record = os.path.join(folder, f"shard-{index}-of-{count}.json")
        if check(os.path.exists(record), f"the shard pod's command wrote no {record}"):
            with open(record, encoding="utf-8") as f:
                doc = json.load(f)
            check(doc.get("partial") is False, f"{record} is partial")

    for p in problems:
        print(f"k8s_manifests_test: {p}", file=sys.stderr)
    if not problems:
        print("k8s_manifests_test: the manifests, the Containerfile and the docs agree")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
