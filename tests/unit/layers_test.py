#!/usr/bin/env python3
"""The layer checker fails on each kind of forbidden include and passes on a clean tree (a small tree of its own)."""
import os
import subprocess
import sys
import tempfile
import unittest

CHECKER = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../scripts/check_layers.py")


def run(files):
    with tempfile.TemporaryDirectory() as root:
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as f:
                f.write(text)
        r = subprocess.run([sys.executable, CHECKER, "--root", root], capture_output=True, text=True)
        return r.returncode, r.stdout


CLEAN = {
    "hls/fast/fast_accel.cc": '#include "hls/fast/fast_types.h"\n#include <cstdint>\n',
    "drivers/fast/fast_driver.cc": '#include "drivers/device/device.h"\n#include "regs/fast_regs.h"\n#include <sys/mman.h>\n',
    "sim/fast/fast_twin.cc": '#include "drivers/device/device.h"\n#include "sw/core/image_io.h"\n#include "Vfast_accel.h"\n',
    "sw/accel/accelerator.cc": '#include "drivers/device/uio_platform.h"\n#include "sim/device/sim_platform.h"\n',
    "sw/fast/fast9.cc": '#include "sw/core/error.h"\n#include <opencv2/core.hpp>\n',
}


class LayerChecker(unittest.TestCase):
    def test_clean_tree_passes(self):
        code, out = run(CLEAN)
        self.assertEqual(code, 0, out)

    def expect_forbidden(self, path, line):
        files = dict(CLEAN)
        files[path] = files.get(path, "") + line + "\n"
        code, out = run(files)
        self.assertEqual(code, 1, out)
        self.assertIn(path, out)

    def test_driver_including_vision(self):
        self.expect_forbidden("drivers/fast/fast_driver.cc", '#include "sw/fast/fast9.h"')

    def test_driver_including_the_twin(self):
        self.expect_forbidden("drivers/fast/fast_driver.cc", '#include "sim/pl/pl_twin.h"')

    def test_driver_including_opencv(self):
        self.expect_forbidden("drivers/fast/fast_driver.cc", "#include <opencv2/core.hpp>")

    def test_hls_kernel_including_vision(self):
        self.expect_forbidden("hls/fast/fast_accel.cc", '#include "sw/fast/fast9.h"')

    def test_hls_kernel_including_opencv(self):
        self.expect_forbidden("hls/fast/fast_accel.cc", "#include <opencv2/core.hpp>")

    def test_vision_reaching_past_the_seam(self):
        self.expect_forbidden("sw/fast/fast9.cc", '#include "drivers/fast/fast_driver.h"')

    def test_vision_including_the_twin(self):
        self.expect_forbidden("sw/sfm/run.cc", '#include "sim/device/sim_platform.h"')

    def test_twin_including_vision(self):
        self.expect_forbidden("sim/fast/fast_twin.cc", '#include "sw/fast/fast9.h"')


if __name__ == "__main__":
    unittest.main()
