#!/usr/bin/env python3
"""Runs the windowed GLFW viewer under Xvfb for a few frames with every technique and
checks the screenshot shows the scene (not a blank or cleared window)."""
import os
import subprocess
import sys

import matplotlib.image as mpimg
import numpy as np


def main():
    viewer, out = sys.argv[1], sys.argv[2]
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if os.path.exists(out):
        os.remove(out)
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", viewer, "--frames", "3", "--screenshot", out]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    print(run.stdout, run.stderr)
    if run.returncode != 0:
        print("FAIL: the viewer exited with", run.returncode)
        return 1
    image = mpimg.imread(out)[:, :, :3]
    background = image[0, 0]
    differs = np.any(np.abs(image - background) > 0.05, axis=2).mean()
    print(f"{differs:.1%} of the window shows the scene")
    if differs < 0.2:
        print("FAIL: the screenshot is (nearly) all background")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
