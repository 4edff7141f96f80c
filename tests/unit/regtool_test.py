#!/usr/bin/env python3
"""Tests of hw/util/regtool.py: address placement, validation messages, generated text, stale-doc check."""

import json
import os
import re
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

    def test_header_has_offsets_and_includes_the_constants(self):
        d = regtool.Desc(self.write(BASE))
        h = regtool.gen_header(d)
        self.assertIn("namespace covis::regs::demo {", h)
        self.assertIn('#include "demo_consts.h"', h)
        self.assertIn("inline constexpr uint32_t kB = 0x18;", h)
        self.assertIn("inline constexpr uint32_t kIdValue = 0x44454D4F;", h)
        c = regtool.gen_consts_header(d)
        self.assertIn("namespace covis {\nnamespace regs {\nnamespace demo {", c)  # C++14: no nested-name syntax
        self.assertNotIn("inline", c)
        self.assertIn("constexpr uint32_t kBCode = 0x000000F0u;", c)
        self.assertIn("constexpr unsigned kBCodeShift = 4;", c)
        self.assertIn("constexpr uint32_t kBErr = 0x00000008u;", c)
        self.assertIn("constexpr uint32_t kDepthDefault = 64;", c)
        self.assertIn("constexpr unsigned kABits = 16;", c)

    def test_constants_reach_every_output(self):
        desc = dict(BASE, constants=[{"name": "MAX_ROWS", "value": 96, "desc": "at most ${MAX_ROWS} rows"},
                                     {"name": "END_WORD", "value": "0x00FFFFFF"}],
                    args=[{"name": "rows", "dir": "in", "desc": "1..${MAX_ROWS}"}])
        d = regtool.Desc(self.write(desc))
        sv = regtool.gen_sv(d)
        self.assertLess(sv.index("package demo_reg_pkg;"), sv.index("module demo_reg_top"))
        self.assertIn("localparam int unsigned MaxRows      = 96;  // at most 96 rows", sv)
        self.assertIn("localparam int unsigned EndWord      = 32'h00FFFFFF;", sv)
        self.assertIn("parameter int unsigned DEPTH = demo_reg_pkg::DepthDefault", sv)
        c = regtool.gen_consts_header(d)
        self.assertIn("constexpr uint32_t kMaxRows = 96;  // at most 96 rows", c)
        self.assertIn("constexpr uint32_t kEndWord = 0x00FFFFFFu;", c)
        table = regtool.gen_doc_table(d)
        self.assertIn("| MAX_ROWS | 96 | `MaxRows` | `kMaxRows` | at most 96 rows |", table)
        self.assertIn("| END_WORD | 0x00FFFFFF | `EndWord` | `kEndWord` |", table)
        self.assertIn("| DEPTH (parameter) | 64 (default) | `DepthDefault` | `kDepthDefault` |", table)
        self.assertIn("| 0x10 | ROWS | RW | 31:0 | 0 | 1..96 |", table)
        self.assertIn("kRows = 0x10;  // RW: 1..96", regtool.gen_header(d))

    def test_sv_package_has_field_masks_and_positions(self):
        sv = regtool.gen_sv(regtool.Desc(self.write(BASE)))
        self.assertIn("localparam logic [31:0] BErr         = 32'h00000008;", sv)
        self.assertIn("localparam int unsigned BErrLsb      = 3;", sv)
        self.assertIn("localparam logic [31:0] BCode        = 32'h000000F0;", sv)
        self.assertIn("localparam int unsigned BCodeLsb     = 4;", sv)
        self.assertIn("localparam int unsigned AddressBits  = 7;", sv)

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
            (dict(BASE, constants=[{"name": "BIG", "value": 2**32}]), "does not fit 32 bits"),
            (dict(BASE, constants=[{"name": "A", "value": 1}, {"name": "A", "value": 2}]), "defined twice"),
            (dict(BASE, args=[{"name": "x", "dir": "in", "desc": "1..${NOPE}"}]), "${NOPE} names no constant"),
            # The register of parameter DEPTH is kDepth, and so would be a constant DEPTH.
            (dict(BASE, constants=[{"name": "DEPTH", "value": 1}]), "both generate the name kDepth"),
            # Found by tests/fuzz/regtool_fuzz.py (each was a Python traceback or, for the width, a silent output).
            (dict(BASE, params=1.5), "params: expected a list"),
            (dict(BASE, constants="A"), "constants: expected a list"),
            (dict(BASE, registers={"name": "r"}), "registers: expected a list"),
            (dict(BASE, params=[{"name": "P", "default": 1, "width": 0}]), "width 0 outside 1..32"),
            (dict(BASE, top=7), "top 7 must match"),
        ]
        for desc, message in cases:
            r = self.run_tool(self.write(desc))
            self.assertEqual(r.returncode, 2, msg=f"{desc}: {r.stderr}")
            self.assertIn(message, r.stderr)
            self.assertIn("demo.regs.json", r.stderr)

    def test_undecodable_and_deeply_nested_files_are_desc_errors(self):
        # Found by tests/fuzz/regtool_fuzz.py: a byte that is not UTF-8 ended in a UnicodeDecodeError traceback.
        path = os.path.join(self.tmp.name, "demo.regs.json")
        with open(path, "wb") as f:
            f.write(json.dumps(BASE).encode()[:-1] + b'"\xa2"}')
        r = self.run_tool(path)
        self.assertEqual(r.returncode, 2, msg=r.stderr)
        self.assertIn("not UTF-8 text: byte 0xa2", r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        r = self.run_tool(self.write(dict(BASE, name="x" * 300)), "--sv-out", self.tmp.name)
        self.assertEqual(r.returncode, 2, msg=r.stderr)
        self.assertIn("cannot write", r.stderr)
        r = self.run_tool(self.write("[" * 100000 + "]" * 100000))
        self.assertEqual(r.returncode, 2, msg=r.stderr)
        self.assertIn("nested too deeply", r.stderr)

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

    def test_real_descriptions_reach_every_output_with_their_values(self):
        """Every constant, parameter default and field of the IPs' descriptions, read here from the JSON itself,
        has its value under its name in the SystemVerilog package, the C++14 header and the doc table."""
        for path in real_descriptions():
            with self.subTest(desc=os.path.relpath(path, ROOT)):
                d = regtool.Desc(path)
                sv = sv_package_values(regtool.gen_sv(d), d.name)
                cxx = cxx_values(regtool.gen_consts_header(d))
                table = regtool.gen_doc_table(d)
                expected = json_facts(path)
                self.assertGreater(len(expected), 0)
                for name, (value, in_sv, in_cxx) in expected.items():
                    if in_sv:
                        self.assertEqual(sv.get(upper_camel(name)), value, msg=f"SV {upper_camel(name)}")
                    if in_cxx:
                        self.assertEqual(cxx.get("k" + upper_camel(name)), value, msg=f"C++ k{upper_camel(name)}")
                with open(path) as f:
                    constants = json.load(f).get("constants", [])
                for c in constants:
                    v = parse(c["value"])
                    spelled = f"0x{v:08X}" if isinstance(c["value"], str) else str(v)
                    self.assertIn(f"| {c['name']} | {spelled} |", table)

    def test_build_uses_the_current_descriptions(self):
        """The generated files the build compiled are what the descriptions give now."""
        gen = os.environ.get("COVIS_GENERATED_DIR")
        if not gen:
            self.skipTest("COVIS_GENERATED_DIR not set (ctest sets it)")
        for path in real_descriptions():
            d = regtool.Desc(path)
            for sub, name, text in (("rtl", f"{d.name}_reg_top.sv", regtool.gen_sv(d)),
                                    ("regs", f"{d.name}_consts.h", regtool.gen_consts_header(d)),
                                    ("regs", f"{d.name}_regs.h", regtool.gen_header(d))):
                with self.subTest(file=name), open(os.path.join(gen, sub, name)) as f:
                    self.assertEqual(f.read(), text, msg=f"{name} is stale: reconfigure the build")

    def test_consts_headers_compile_as_cxx14_with_the_json_values(self):
        """The HLS kernels include <ip>_consts.h under Vitis HLS's C++14: compile each with static_asserts of the
        values read from the JSON (a value that drifted from the description fails to compile)."""
        cxx = os.environ.get("COVIS_CXX")
        if not cxx:
            self.skipTest("COVIS_CXX not set (ctest sets it)")
        for path in real_descriptions():
            d = regtool.Desc(path)
            with self.subTest(desc=d.name):
                with open(os.path.join(self.tmp.name, f"{d.name}_consts.h"), "w") as f:
                    f.write(regtool.gen_consts_header(d))
                src = os.path.join(self.tmp.name, f"{d.name}_check.cc")
                with open(src, "w") as f:
                    f.write(f'#include "{d.name}_consts.h"\n')
                    for name, (value, _, in_cxx) in json_facts(path).items():
                        if in_cxx:
                            f.write(f"static_assert(covis::regs::{d.name}::k{upper_camel(name)} == {value}u, "
                                    f"\"{name}\");\n")
                r = subprocess.run([cxx, "-std=c++14", "-Wall", "-Wextra", "-Werror", "-pedantic", "-fsyntax-only",
                                    src], capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, msg=r.stderr)

    def test_doc_without_markers_is_an_error(self):
        doc = os.path.join(self.tmp.name, "plain.md")
        with open(doc, "w") as f:
            f.write("# no markers\n")
        r = self.run_tool(self.write(BASE), "--doc", doc)
        self.assertEqual(r.returncode, 2)
        self.assertIn("BEGIN REGISTERS", r.stderr)


def real_descriptions():
    paths = []
    for ip in sorted(os.listdir(os.path.join(ROOT, "hw", "ip"))):
        data = os.path.join(ROOT, "hw", "ip", ip, "data")
        if os.path.isdir(data):
            paths += [os.path.join(data, n) for n in sorted(os.listdir(data)) if n.endswith(".regs.json")]
    return paths


def parse(value):
    return int(value, 0) if isinstance(value, str) else value


def upper_camel(name):
    return "".join(p.capitalize() for p in name.split("_") if p)


def json_facts(path):
    """{name: (value, in SystemVerilog, in C++)} straight from the JSON, without regtool."""
    with open(path) as f:
        raw = json.load(f)
    facts = {}
    for c in raw.get("constants", []):
        facts[c["name"]] = (parse(c["value"]), True, True)
    for p in raw.get("params", []):
        facts[p["name"] + "_DEFAULT"] = (parse(p["default"]), True, True)
    for a in raw["args"]:
        for fld in a.get("fields", []):
            bits = fld.get("bits", 1)
            facts[f"{a['name']}_{fld['name']}"] = (((1 << bits) - 1) << fld["lsb"], True, True)
            facts[f"{a['name']}_{fld['name']}_lsb"] = (fld["lsb"], True, False)
    return facts


def sv_package_values(sv, name):
    body = sv[sv.index(f"package {name}_reg_pkg;"):sv.index("endpackage")]
    out = {}
    for m in re.finditer(r"localparam (?:logic \[31:0\]|int unsigned) +(\w+) += ([^;]+);", body):
        lit = m.group(2).strip()
        out[m.group(1)] = int(lit[4:], 16) if lit.startswith("32'h") else int(lit)
    return out


def cxx_values(text):
    return {m.group(1): int(m.group(2).rstrip("u"), 0)
            for m in re.finditer(r"constexpr \w+ (k\w+) = (0x[0-9A-F]+u|\d+);", text)}


if __name__ == "__main__":
    unittest.main()
