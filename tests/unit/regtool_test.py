#!/usr/bin/env python3
"""Tests of hw/util/regtool.py: address placement, validation messages, generated text, stale-doc check."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ.get("COVIS_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
TOOL = os.path.join(ROOT, "hw", "util", "regtool.py")
sys.path.insert(0, os.path.dirname(TOOL))
import regtool  # noqa: E402

BASE = {
    "name": "demo", "id": "0x44454D4F", "version": "0x00020001",
    "params": [{"name": "DEPTH", "default": 64}],
    "args": [
        {"name": "a", "dir": "in", "width": 16, "reset": 5},
        {"name": "b", "dir": "out", "fields": [{"name": "err", "lsb": 3}, {"name": "code", "lsb": 4, "bits": 4}]},
        {"name": "c", "dir": "in", "offset": "0x40"},
    ],
    "registers": [{"name": "features", "value": 3}],
}


class RegtoolTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, desc, name="demo.regs.json"):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(desc if isinstance(desc, str) else json.dumps(desc))
        return path

    def run_tool(self, *args):
        return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)

    def test_layout_follows_the_hls_convention(self):
        d = regtool.Desc(self.write(BASE))
        offsets = {r.name: r.offset for r in d.regs}
        self.assertEqual(offsets["ctrl"], 0x00)
        self.assertEqual(offsets["isr"], 0x0C)
        self.assertEqual(offsets["a"], 0x10)
        self.assertEqual(offsets["b"], 0x18)
        self.assertEqual(offsets["b_ctrl"], 0x1C)
        self.assertEqual(offsets["c"], 0x40)  # pinned
        self.assertEqual(offsets["id"], 0x48)
        self.assertEqual(offsets["version"], 0x50)
        self.assertEqual(offsets["depth"], 0x58)
        self.assertEqual(offsets["features"], 0x60)
        self.assertEqual(d.addr_width, 7)

    def test_header_has_offsets_masks_and_values(self):
        d = regtool.Desc(self.write(BASE))
        h = regtool.gen_header(d)
        self.assertIn("namespace covis::regs::demo {", h)
        self.assertIn("inline constexpr uint32_t kB = 0x18;", h)
        self.assertIn("inline constexpr uint32_t kBCode = 0x000000F0u;", h)
        self.assertIn("inline constexpr uint32_t kBErr = 0x00000008u;", h)
        self.assertIn("inline constexpr uint32_t kIdValue = 0x44454D4F;", h)
        self.assertIn("inline constexpr uint32_t kDepthDefault = 64;", h)

    def test_sv_decodes_every_register(self):
        sv = regtool.gen_sv(regtool.Desc(self.write(BASE)))
        self.assertIn("module demo_reg_top #(", sv)
        self.assertIn("output logic [15:0] a_o", sv)
        self.assertIn("input  logic b_vld_i", sv)
        self.assertIn("WordFeatures: rd_value = 32'h00000003;", sv)
        self.assertIn("WordDepth: rd_value = 32'(DEPTH);", sv)
        self.assertIn("RespSlvErr", sv)

    def test_bad_descriptions_name_the_problem(self):
        cases = [
            ("{not json", "not valid JSON"),
            (dict(BASE, name="Bad-Name"), "name 'Bad-Name'"),
            (dict(BASE, args=[{"name": "x", "dir": "sideways"}]), "dir must be"),
            (dict(BASE, args=[{"name": "x", "dir": "in", "width": 33}]), "width 33 outside 1..32"),
            (dict(BASE, args=[{"name": "x", "dir": "in", "offset": "0x14"}]), "8-byte aligned"),
            (dict(BASE, args=[{"name": "x", "dir": "in"}, {"name": "x", "dir": "in"}]), "used twice"),
            (dict(BASE, args=[{"name": "x", "dir": "out", "fields": [{"name": "f", "lsb": 0, "bits": 2},
                                                                     {"name": "g", "lsb": 1}]}]), "overlaps"),
            (dict(BASE, bogus=1), "unknown key 'bogus'"),
            ({k: v for k, v in BASE.items() if k != "id"}, "missing key 'id'"),
        ]
        for desc, message in cases:
            r = self.run_tool(self.write(desc))
            self.assertEqual(r.returncode, 2, msg=f"{desc}: {r.stderr}")
            self.assertIn(message, r.stderr)
            self.assertIn("demo.regs.json", r.stderr)

    def test_doc_check_detects_a_stale_table(self):
        json_path = self.write(BASE)
        doc = os.path.join(self.tmp.name, "demo.md")
        with open(doc, "w") as f:
            f.write("# demo\n<!-- BEGIN REGISTERS -->\nold\n<!-- END REGISTERS -->\ntail\n")
        self.assertEqual(self.run_tool(json_path, "--doc", doc, "--check").returncode, 1)
        self.assertEqual(self.run_tool(json_path, "--doc", doc).returncode, 0)
        self.assertEqual(self.run_tool(json_path, "--doc", doc, "--check").returncode, 0)
        with open(doc) as f:
            text = f.read()
        self.assertIn("| 0x18 | B | RO |", text)
        self.assertTrue(text.endswith("<!-- END REGISTERS -->\ntail\n"))

    def test_doc_without_markers_is_an_error(self):
        doc = os.path.join(self.tmp.name, "plain.md")
        with open(doc, "w") as f:
            f.write("# no markers\n")
        r = self.run_tool(self.write(BASE), "--doc", doc)
        self.assertEqual(r.returncode, 2)
        self.assertIn("BEGIN REGISTERS", r.stderr)


if __name__ == "__main__":
    unittest.main()
