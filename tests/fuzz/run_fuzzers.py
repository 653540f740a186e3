#!/usr/bin/env python3
"""Builds the libFuzzer targets in a clang ASan+UBSan build of their own and runs each for
a bounded time over the seed corpus (the shipped models). Fails on any crash, leak, UB
report or timeout; prints executions/second. Exit 77 (skipped) when clang is missing.

    run_fuzzers.py --source DIR --work DIR --seconds N [--only NAME] --seeds FILE...
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

FUZZERS = ["fuzz_gltf", "fuzz_abi"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seconds", type=int, default=30)
    ap.add_argument("--python", default="/usr/bin/python3")
    ap.add_argument("--only", choices=FUZZERS)
    ap.add_argument("--seeds", nargs="*", default=[])
    # libFuzzer's random seed: 0 picks one per run (long runs); the bounded run in the tests
    # passes a fixed one, so that a gating test explores the same inputs on every machine
    # (as far as its time allows) instead of failing on whatever a new seed happens to find.
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    clang = shutil.which("clang-14") or shutil.which("clang")
    clangxx = shutil.which("clang++-14") or shutil.which("clang++")
    if not clang or not clangxx:
        print("fuzz: clang is not installed (scripts/install-deps installs clang and libclang-rt-14-dev)")
        return 77
    build = os.path.join(args.work, "build")
    configure = ["cmake", "-S", args.source, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Sanitize",
                 "-DCMAKE_C_COMPILER=" + clang, "-DCMAKE_CXX_COMPILER=" + clangxx,
                 "-DANTUMBRA_SANITIZE=ON", "-DANTUMBRA_BUILD_FUZZERS=ON", "-DANTUMBRA_BUILD_TESTS=OFF",
                 "-DPython3_EXECUTABLE=" + args.python]
    if shutil.which("ccache"):
        configure += ["-DCMAKE_C_COMPILER_LAUNCHER=ccache", "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"]
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "--target", "fuzzers"], check=True)

    env = dict(os.environ)
    env["ASAN_OPTIONS"] = "detect_leaks=1:allocator_may_return_null=1"
    env["LSAN_OPTIONS"] = "suppressions=" + os.path.join(args.source, "tests/sanitizers/lsan.supp")
    env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1"
    env.pop("ANTUMBRA_PLUGIN_PATH", None)
    # The shared ASan runtime (-shared-libsan) must come before libc's allocator.
    runtime = subprocess.run([clang, "-print-file-name=libclang_rt.asan-x86_64.so"], check=True,
                             stdout=subprocess.PIPE, text=True).stdout.strip()
    env["LD_PRELOAD"] = runtime
    failed = False
    for name in [args.only] if args.only else FUZZERS:
        corpus = os.path.join(args.work, "corpus", name)
        os.makedirs(corpus, exist_ok=True)
        for seed in args.seeds:
            shutil.copy(seed, corpus)
        artifacts = os.path.join(args.work, "artifacts", name) + "/"
        os.makedirs(artifacts, exist_ok=True)
        cmd = [os.path.join(build, "bin", name), corpus, "-max_total_time=%d" % args.seconds,
               "-max_len=131072", "-timeout=30", "-rss_limit_mb=4096", "-print_final_stats=1", "-seed=%d" % args.seed,
               "-artifact_prefix=" + artifacts]
        run = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        out = run.stdout
        units = re.findall(r"stat::number_of_executed_units:\s*(\d+)", out)
        speed = re.findall(r"stat::average_exec_per_sec:\s*(\d+)", out)
        crashes = len(os.listdir(artifacts))
        print("%s: %s executions in %d s (%s exec/s), corpus %d inputs, %d crash artifacts, exit %d" %
              (name, units[-1] if units else "?", args.seconds, speed[-1] if speed else "?",
               len(os.listdir(corpus)), crashes, run.returncode))
        if run.returncode != 0:
            failed = True
            print(out[-6000:])
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
