#!/usr/bin/env python3
"""regtool: one register description per accelerator -> RTL register block and package, C++ constants, doc table.

Usage:
  regtool.py DESC.regs.json --sv-out DIR        writes DIR/<name>_reg_top.sv (package <name>_reg_pkg, then the
                                                module <name>_reg_top)
  regtool.py DESC.regs.json --header-out DIR    writes DIR/<name>_consts.h (C++14) and DIR/<name>_regs.h
  regtool.py DESC.regs.json --doc FILE          rewrites the tables between the markers in FILE
  regtool.py DESC.regs.json --doc FILE --check  exits 1 if the tables in FILE are not what --doc would write
  regtool.py DESC.regs.json --print-map         prints offset/name/access lines (for scripts)

The options combine; errors in the description exit 2 with a message naming the file and the field.

Register description format (JSON, one object)
----------------------------------------------
{
  "name": "fast",                   # kernel name: [a-z][a-z0-9_]*; module <name>_reg_top, package <name>_reg_pkg,
                                    # namespace covis::regs::<name>, headers <name>_consts.h and <name>_regs.h
  "top": "fast_accel",              # the accelerator's top module / HLS top function (documentation only)
  "summary": "one line",            # goes into the headers of the generated files
  "id": "0x46415354",               # value of the read-only ID register (number or "0x..." string)
  "version": "0x00010000",          # value of the read-only VERSION register (major<<16 | minor<<8 | patch)
  "params": [                       # SystemVerilog parameters of the IP; each becomes a parameter of the
    {"name": "MAX_WIDTH",           #   register block and, unless "register": false, a read-only register
     "default": 2048,               #   holding the parameter's value (so software reads the build's limit);
     "width": 32,                   #   the default is the fact <Name>Default (see below)
     "desc": "..."}
  ],
  "constants": [                    # compile-time facts the RTL, the HLS kernel, the drivers and the docs share
    {"name": "MAX_HEIGHT", "value": 4095, "desc": "..."}  # (no register); value 0..2^32-1, a "0x..." string
  ],                                                       # keeps the hex spelling in every output
  "args": [                         # scalar arguments in HLS order, from 0x10, one every 8 bytes
    {"name": "width",               #   [a-z][a-z0-9_]*
     "dir": "in",                   #   "in": read/write, drives <name>_o of the register block;
                                    #   "out": read-only, loaded from <name>_i when <name>_vld_i is high; the word
                                    #   at offset+4 carries bit 0 = <name>_ap_vld, cleared when that word is read
     "width": 32,                   #   1..32 data bits (Vitis places wider scalars in two words: not supported)
     "reset": 0,                    #   reset value (in only; default 0)
     "desc": "...",
     "fields": [                    #   optional named bits / bit ranges (masks in every output, doc rows)
       {"name": "bad_width", "lsb": 0, "bits": 1, "desc": "..."}
     ]}
  ],
  "registers": [                    # further read-only constant registers after ID, VERSION and the params
    {"name": "features", "value": "0x1", "desc": "..."}
  ]
}
Every "desc" (and the summary) may name a constant as ${NAME}; the outputs show its value instead, so a limit is
written once even where the text quotes it.

Facts: the values of the description that code uses, each under one name per language, generated from here so
that no layer writes the number itself. C++ k<Camel> in <name>_consts.h (C++14, for the HLS kernels; <name>_regs.h
includes it), SystemVerilog <Camel> in <name>_reg_pkg (e.g. match_reg_pkg::MaxK):
  constants             MAX_K              -> kMaxK / MaxK
  parameter defaults    LANES              -> kLanesDefault / LanesDefault
  field masks           status.bad_k       -> kStatusBadK / StatusBadK (a 32-bit mask)
  field positions       status.bad_k       -> StatusBadKLsb (SystemVerilog, every field), kStatusCodeShift (C++,
                                              fields wider than one bit)
  argument widths       width              -> kWidthBits (C++)
  address bits                             -> AddressBits (SystemVerilog; C++ kAddressBits in <name>_regs.h)

Address map: 0x00 CTRL, 0x04 GIE, 0x08 IER, 0x0C ISR (the ap_ctrl_hs block of a Vitis HLS export), the args from
0x10 one every 8 bytes (in JSON order), then ID, VERSION, one register per exposed param and the extra
registers, again one every 8 bytes. An "offset" key on an arg or register pins it (must be 8-byte aligned, not
below the automatic position of the entry before it); the following entries continue after it.

Bus semantics of the generated block (AXI4-Lite, 32-bit data):
  * CTRL bit0 ap_start (R/W; set by writing 1, cleared by the core's ap_ready unless auto_restart), bit1 ap_done
    (R, clear on read), bit2 ap_idle (R), bit3 ap_ready (R, clear on read), bit7 auto_restart (R/W).
  * GIE bit0; IER bit0 done, bit1 ready; ISR bits set on done/ready when the IER bit is set, toggled by writing 1.
    interrupt = GIE & |(IER & ISR).
  * Mapped addresses answer OKAY (writes to read-only registers are ignored); unmapped addresses answer SLVERR
    (RRESP/BRESP = 2'b10) and read as 0. The two low address bits are ignored; WSTRB selects bytes of R/W words.
"""

import argparse
import os
import re
import sys

from desc_json import DescError, load_object, parse_int

CTRL, GIE, IER, ISR = 0x00, 0x04, 0x08, 0x0C
ARG_BASE = 0x10
STRIDE = 8
BEGIN_MARK = "<!-- BEGIN REGISTERS -->"
END_MARK = "<!-- END REGISTERS -->"
NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
PARAM_RE = re.compile(r"^[A-Z][A-Z0-9_]*$")
PLACEHOLDER_RE = re.compile(r"\$\{([^}]*)\}")
TOP_KEYS = {"name", "top", "summary", "id", "version", "params", "constants", "args", "registers"}

# Names regs.h defines besides the offsets and the facts (a fact or offset of the same name would not compile).
FIXED_CXX_NAMES = {"kAddressSpan", "kAddressBits", "kIdValue", "kVersionValue", "kVersionMajor", "kCtrlStart",
                   "kCtrlDone", "kCtrlIdle", "kCtrlReady", "kCtrlAutoRestart", "kIrqDone", "kIrqReady", "kOutValid",
                   "kRegisters", "Access", "RegisterInfo"}


def camel(name):
    return "".join(p[:1].upper() + p[1:].lower() for p in re.split(r"_+", name) if p)


def check_u32(value, where):
    if not 0 <= value < 2**32:
        raise DescError(f"{where}: {value} does not fit 32 bits")
    return value


class Reg:
    """One 32-bit word of the map."""

    def __init__(self, name, offset, access, kind, desc, width=32, reset=0, value=None, param=None, fields=(),
                 arg=None):
        self.name = name          # register name (lower case)
        self.offset = offset
        self.access = access      # "RW", "RO", "RO/COR"
        self.kind = kind          # "in", "out", "out_ctrl", "const", "param"
        self.desc = desc
        self.width = width
        self.reset = reset
        self.value = value        # const value
        self.param = param        # param name for kind == "param"
        self.fields = list(fields)
        self.arg = arg            # the arg name for out_ctrl


class Fact:
    """One value of the description under its C++ name (k<Camel>) and/or SystemVerilog package name (<Camel>)."""

    def __init__(self, name, value, desc, cxx=True, sv=True, cxx_type="uint32_t", mask=False, hex_spelling=False,
                 group=""):
        self.name = name                # snake or upper case; both languages spell it camel(name)
        self.value = value
        self.desc = desc
        self.cxx = cxx                  # in <name>_consts.h
        self.sv = sv                    # in <name>_reg_pkg
        self.cxx_type = cxx_type
        self.mask = mask                # a field mask: hex everywhere, `logic [31:0]` in SystemVerilog
        self.hex = mask or hex_spelling
        self.group = group              # "constant", "param", "field", "width", "address"

    @property
    def cxx_name(self):
        return "k" + camel(self.name)

    @property
    def sv_name(self):
        return camel(self.name)

    def cxx_literal(self):
        return f"0x{self.value:08X}u" if self.hex else str(self.value)

    def sv_literal(self):
        return f"32'h{self.value:08X}" if self.hex else str(self.value)

    def doc_literal(self):
        return f"0x{self.value:08X}" if self.hex else str(self.value)


# ------------------------------------------------------------------------------------------------- description
class Desc:
    def __init__(self, path):
        self.path = path
        raw = self._load(path)
        self.name = raw["name"]
        if not isinstance(self.name, str) or not NAME_RE.match(self.name):
            raise DescError(f"{path}: name {self.name!r} must match [a-z][a-z0-9_]*")
        self.top = raw.get("top", self.name + "_accel")
        if not isinstance(self.top, str) or not NAME_RE.match(self.top):
            raise DescError(f"{path}: top {self.top!r} must match [a-z][a-z0-9_]*")
        self.id = check_u32(parse_int(raw["id"], f"{path}: id"), f"{path}: id")
        self.version = check_u32(parse_int(raw["version"], f"{path}: version"), f"{path}: version")
        self.constants = self._parse_constants(self._list(raw.get("constants", []), f"{path}: constants"))
        self.summary = self.text(raw.get("summary", ""), f"{path}: summary")
        self.params = self._parse_params(self._list(raw.get("params", []), f"{path}: params"))
        self.regs = self._control_regs()
        self.args = []
        pos = self._parse_args(raw["args"])
        pos = self._place({}, pos, path)
        pos = self._add_identity_regs(pos)
        pos = self._add_param_regs(pos)
        self._parse_registers(self._list(raw.get("registers", []), f"{path}: registers"), pos)
        self._check_register_names()
        self.span = max(r.offset for r in self.regs) + 4
        self.addr_width = max(4, (self.span - 1).bit_length())
        self.facts = collect_facts(self)
        self._check_generated_names()

    # -- loading and shared checks
    @staticmethod
    def _load(path):
        raw = load_object(path, TOP_KEYS, ("name", "id", "version", "args"))
        if not isinstance(raw["args"], list):
            raise DescError(f"{path}: args must be a list")
        return raw

    @staticmethod
    def _list(items, where):
        if not isinstance(items, list):
            raise DescError(f"{where}: expected a list, got {items!r}")
        return items

    @staticmethod
    def _keys(obj, where, allowed):
        if not isinstance(obj, dict):
            raise DescError(f"{where}: expected an object")
        for k in obj:
            if k not in allowed:
                raise DescError(f"{where}: unknown key '{k}' (known: {', '.join(sorted(allowed))})")

    @staticmethod
    def _place(obj, pos, where):
        if "offset" in obj:
            off = parse_int(obj["offset"], where + ".offset")
            if off % STRIDE or off < pos:
                raise DescError(f"{where}: offset 0x{off:x} must be 8-byte aligned and >= 0x{pos:x}")
            return off
        return pos

    def text(self, s, where):
        """A description text with every ${CONSTANT} replaced by the constant's value as the outputs spell it."""
        if not isinstance(s, str):
            raise DescError(f"{where}: expected a string, got {s!r}")

        def value(m):
            c = self.constants.get(m.group(1))
            if c is None:
                known = ", ".join(self.constants) or "none"
                raise DescError(f"{where}: ${{{m.group(1)}}} names no constant (constants: {known})")
            return c["spelled"]
        return PLACEHOLDER_RE.sub(value, s)

    # -- params and constants
    def _parse_constants(self, items):
        out = {}
        for i, c in enumerate(items):
            where = f"{self.path}: constants[{i}]"
            self._keys(c, where, {"name", "value", "desc"})
            if not isinstance(c.get("name"), str) or not PARAM_RE.match(c["name"]):
                raise DescError(f"{where}: name must match [A-Z][A-Z0-9_]*")
            if c["name"] in out:
                raise DescError(f"{where}: constant '{c['name']}' defined twice")
            value = check_u32(parse_int(c.get("value"), where + ".value"), where + ".value")
            hex_spelling = isinstance(c.get("value"), str) and c["value"].lower().startswith("0x")
            out[c["name"]] = {"name": c["name"], "value": value, "hex": hex_spelling,
                              "spelled": f"0x{value:08X}" if hex_spelling else str(value), "raw_desc": c.get("desc", "")}
        # Descriptions of constants may quote other constants, so they are expanded once all values are known.
        self.constants = out
        for i, c in enumerate(out.values()):
            c["desc"] = self.text(c.pop("raw_desc"), f"{self.path}: constants[{i}].desc")
        return out

    def _parse_params(self, items):
        params = []
        for i, p in enumerate(items):
            where = f"{self.path}: params[{i}]"
            self._keys(p, where, {"name", "default", "width", "desc", "register"})
            if not isinstance(p.get("name"), str) or not PARAM_RE.match(p["name"]):
                raise DescError(f"{where}: name must match [A-Z][A-Z0-9_]*")
            if "default" not in p:
                raise DescError(f"{where}: missing 'default'")
            width = parse_int(p.get("width", 32), where + ".width")
            if not 1 <= width <= 32:
                raise DescError(f"{where} ({p['name']}): width {width} outside 1..32")
            params.append({"name": p["name"],
                           "default": check_u32(parse_int(p["default"], where + ".default"), where + ".default"),
                           "width": width,
                           "desc": self.text(p.get("desc", ""), where + ".desc"),
                           "register": bool(p.get("register", True))})
        return params

    # -- the map
    @staticmethod
    def _control_regs():
        return [
            Reg("ctrl", CTRL, "mixed", "ctrl", "ap_ctrl_hs control: start, done, idle, ready, auto_restart"),
            Reg("gie", GIE, "RW", "gie", "global interrupt enable (bit 0)"),
            Reg("ier", IER, "RW", "ier", "interrupt enable: bit 0 done, bit 1 ready"),
            Reg("isr", ISR, "RW/TOW", "isr", "interrupt status: bit 0 done, bit 1 ready; write 1 to toggle"),
        ]

    def _parse_args(self, items):
        pos = ARG_BASE
        for i, a in enumerate(items):
            where = f"{self.path}: args[{i}]"
            self._keys(a, where, {"name", "dir", "width", "reset", "desc", "fields", "offset"})
            name = a.get("name")
            if not isinstance(name, str) or not NAME_RE.match(name):
                raise DescError(f"{where}: name {name!r} must match [a-z][a-z0-9_]*")
            d = a.get("dir")
            if d not in ("in", "out"):
                raise DescError(f"{where} ({name}): dir must be \"in\" or \"out\", got {d!r}")
            width = parse_int(a.get("width", 32), f"{where}.width")
            if not 1 <= width <= 32:
                raise DescError(f"{where} ({name}): width {width} outside 1..32")
            reset = parse_int(a.get("reset", 0), f"{where}.reset")
            if d == "out" and "reset" in a:
                raise DescError(f"{where} ({name}): 'reset' only applies to dir \"in\"")
            if not 0 <= reset < 2**width:
                raise DescError(f"{where} ({name}): reset {reset} does not fit {width} bits")
            pos = self._place(a, pos, where)
            fields = self._fields(a.get("fields", []), width, f"{where} ({name})")
            desc = self.text(a.get("desc", ""), where + ".desc")
            if d == "in":
                self.regs.append(Reg(name, pos, "RW", "in", desc, width, reset, fields=fields))
            else:
                self.regs.append(Reg(name, pos, "RO", "out", desc, width, fields=fields))
                self.regs.append(Reg(name + "_ctrl", pos + 4, "RO/COR", "out_ctrl",
                                     f"bit 0: {name}_ap_vld, set when the core writes {name}, cleared on read",
                                     1, arg=name))
            self.args.append({"name": name, "dir": d, "width": width, "offset": pos})
            pos += STRIDE
        return pos

    def _fields(self, fields, width, where):
        out = []
        used = 0
        if not isinstance(fields, list):
            raise DescError(f"{where}: fields must be a list")
        for j, f in enumerate(fields):
            fw = f"{where}.fields[{j}]"
            self._keys(f, fw, {"name", "lsb", "bits", "desc"})
            if not isinstance(f.get("name"), str) or not NAME_RE.match(f["name"]):
                raise DescError(f"{fw}: name must match [a-z][a-z0-9_]*")
            lsb = parse_int(f.get("lsb"), fw + ".lsb")
            bits = parse_int(f.get("bits", 1), fw + ".bits")
            if bits < 1 or lsb < 0 or lsb + bits > width:
                raise DescError(f"{fw} ({f['name']}): bits {lsb}+{bits} outside the {width}-bit register")
            mask = ((1 << bits) - 1) << lsb
            if used & mask:
                raise DescError(f"{fw} ({f['name']}): overlaps another field")
            used |= mask
            out.append({"name": f["name"], "lsb": lsb, "bits": bits, "desc": self.text(f.get("desc", ""), fw + ".desc")})
        return out

    def _add_identity_regs(self, pos):
        self.regs.append(Reg("id", pos, "RO", "const", "IP identifier; a driver refuses any other value",
                             value=self.id))
        pos += STRIDE
        self.regs.append(Reg("version", pos, "RO", "const",
                             "register-map version (major << 16 | minor << 8 | patch); a driver refuses another "
                             "major", value=self.version))
        return pos + STRIDE

    def _add_param_regs(self, pos):
        for p in self.params:
            if p["register"]:
                self.regs.append(Reg(p["name"].lower(), pos, "RO", "param",
                                     f"value of the RTL parameter {p['name']} this instance was built with",
                                     p["width"], param=p["name"]))
                pos += STRIDE
        return pos

    def _parse_registers(self, items, pos):
        for i, r in enumerate(items):
            where = f"{self.path}: registers[{i}]"
            self._keys(r, where, {"name", "value", "desc", "offset"})
            if not isinstance(r.get("name"), str) or not NAME_RE.match(r["name"]):
                raise DescError(f"{where}: name must match [a-z][a-z0-9_]*")
            pos = self._place(r, pos, where)
            value = parse_int(r.get("value"), where + ".value")
            if not 0 <= value < 2**32:
                raise DescError(f"{where}: value does not fit 32 bits")
            self.regs.append(Reg(r["name"], pos, "RO", "const", self.text(r.get("desc", ""), where + ".desc"),
                                 value=value))
            pos += STRIDE

    def _check_register_names(self):
        seen = set()
        for r in self.regs:
            if r.name in seen:
                raise DescError(f"{self.path}: register name '{r.name}' used twice")
            seen.add(r.name)

    def _check_generated_names(self):
        """Two entries that generate the same identifier (a constant MAX_HEIGHT and the register of a parameter
        MAX_HEIGHT both give kMaxHeight) would not compile; say which."""
        cxx = {n: "regs.h" for n in FIXED_CXX_NAMES}
        for r in self.regs:
            self._claim(cxx, "k" + camel(r.name), f"register '{r.name}'")
        sv = {}
        for f in self.facts:
            if f.cxx:
                self._claim(cxx, f.cxx_name, f"{f.group} '{f.name}'")
            if f.sv:
                self._claim(sv, f.sv_name, f"{f.group} '{f.name}'")

    def _claim(self, names, name, what):
        if name in names:
            raise DescError(f"{self.path}: {what} and {names[name]} both generate the name {name}")
        names[name] = what


def collect_facts(d):
    """Every fact of the description, in the order the outputs list them."""
    facts = []
    for r in d.regs:
        if r.kind not in ("in", "out"):
            continue
        facts.append(Fact(f"{r.name}_bits", r.width, f"data bits of {r.name}", sv=False, cxx_type="unsigned",
                          group="width"))
        for f in r.fields:
            mask = ((1 << f["bits"]) - 1) << f["lsb"]
            base = f"{r.name}_{f['name']}"
            facts.append(Fact(base, mask, f["desc"], mask=True, group="field"))
            facts.append(Fact(base + "_lsb", f["lsb"], f"lowest bit of {r.name}.{f['name']}", cxx=False,
                              group="field"))
            if f["bits"] > 1:
                facts.append(Fact(base + "_shift", f["lsb"], f"lowest bit of {r.name}.{f['name']}", sv=False,
                                  cxx_type="unsigned", group="field"))
    for p in d.params:
        facts.append(Fact(p["name"] + "_DEFAULT", p["default"], p["desc"], group="param"))
    for c in d.constants.values():
        facts.append(Fact(c["name"], c["value"], c["desc"], hex_spelling=c["hex"], group="constant"))
    facts.append(Fact("ADDRESS_BITS", d.addr_width, "AXI4-Lite address bits of the register block", cxx=False,
                      group="address"))
    return facts


def generated_banner(d, what):
    return f"// {what}: GENERATED by hw/util/regtool.py from {os.path.basename(d.path)}; do not edit."


# ----------------------------------------------------------------------------------------------- SystemVerilog
def gen_sv(d):
    """The package with the facts, then the register block (one file, so every flow that reads the block -- the
    CMake source lists, scripts/synth* -- reads the package before the RTL that imports it)."""
    parts = [sv_package(d), sv_module_header(d), sv_word_map(d), sv_write_channel(d), sv_write_decode(d),
             sv_read_channel(d), sv_control(d), sv_arg_registers(d), sv_read_mux(d), sv_read_response(d),
             sv_module_end()]
    return "\n".join(line for part in parts for line in part) + "\n"


def sv_package(d):
    L = [f"// {d.name}_reg_pkg / {d.name}_reg_top: facts and AXI4-Lite register block of {d.top}.",
         generated_banner(d, "Package and module")]
    if d.summary:
        L.append(f"// {d.summary}")
    L += ["",
          "// The package shares the register block's file (hence the name waiver): whoever reads the block gets it.",
          "// It lists every fact of the description, so an IP uses some of them (hence the unused waiver).",
          "/* verilator lint_off DECLFILENAME */",
          "/* verilator lint_off UNUSEDPARAM */",
          f"package {d.name}_reg_pkg;"]
    width = max(len(f.sv_name) for f in d.facts if f.sv)
    for f in (f for f in d.facts if f.sv):
        ty = "logic [31:0]" if f.mask else "int unsigned"
        L.append(f"  localparam {ty:<12} {f.sv_name:<{width}} = {f.sv_literal()};  // {f.desc}".rstrip())
    L += [f"endpackage : {d.name}_reg_pkg", "/* verilator lint_on UNUSEDPARAM */", "/* verilator lint_on DECLFILENAME */",
          ""]
    return L


def sv_module_header(d):
    L = ["// ap_ctrl_hs control at 0x00..0x0C; arguments from 0x10; unmapped addresses answer SLVERR."]
    params = ",\n".join(f"  parameter int unsigned {p['name']} = {d.name}_reg_pkg::{camel(p['name'] + '_DEFAULT')}"
                        for p in d.params)
    L.append(f"module {d.name}_reg_top" + (f" #(\n{params}\n)" if params else "") + " (")
    ports = sv_ports(d)
    for i, p in enumerate(ports):
        if p.startswith("//"):
            L.append("  " + p)
            continue
        last = all(q.startswith("//") for q in ports[i + 1:])
        L.append("  " + p + ("" if last else ","))
    L += [");", ""]
    return L


def sv_ports(d):
    """Port declarations (and comment lines) of the register block, without separators."""
    aw = d.addr_width
    ports = [
        "input  logic clk_i",
        "input  logic rst_i",
        "// AXI4-Lite slave",
        "input  logic        s_axi_awvalid_i",
        "output logic        s_axi_awready_o",
        f"input  logic [{aw - 1}:0]  s_axi_awaddr_i",
        "input  logic        s_axi_wvalid_i",
        "output logic        s_axi_wready_o",
        "input  logic [31:0] s_axi_wdata_i",
        "input  logic [3:0]  s_axi_wstrb_i",
        "output logic        s_axi_bvalid_o",
        "input  logic        s_axi_bready_i",
        "output logic [1:0]  s_axi_bresp_o",
        "input  logic        s_axi_arvalid_i",
        "output logic        s_axi_arready_o",
        f"input  logic [{aw - 1}:0]  s_axi_araddr_i",
        "output logic        s_axi_rvalid_o",
        "input  logic        s_axi_rready_i",
        "output logic [31:0] s_axi_rdata_o",
        "output logic [1:0]  s_axi_rresp_o",
        "// ap_ctrl_hs towards the core",
        "output logic ap_start_o",
        "input  logic ap_done_i",
        "input  logic ap_idle_i",
        "input  logic ap_ready_i",
        "output logic interrupt_o",
    ]
    for r in d.regs:
        if r.kind == "in":
            ports.append(f"output logic [{r.width - 1}:0] {r.name}_o")
        elif r.kind == "out":
            ports.append(f"input  logic [{r.width - 1}:0] {r.name}_i")
            ports.append(f"input  logic {r.name}_vld_i")
    return ports


def sv_word_map(d):
    aw = d.addr_width
    L = ["  localparam logic [1:0] RespOkay   = 2'b00;",
         "  localparam logic [1:0] RespSlvErr = 2'b10;",
         "",
         f"  localparam int unsigned WordBits = {aw - 2};"]
    for r in d.regs:
        L.append(f"  localparam logic [WordBits-1:0] Word{camel(r.name)} = {aw - 2}'d{r.offset // 4};  // 0x{r.offset:02X}")
    L.append("")
    return L


def sv_write_channel(d):
    aw = d.addr_width
    return [
        "  // Write channel: address and data may arrive in either order; the response waits for both.",
        "  logic              aw_held_q, w_held_q, bvalid_q;",
        "  logic [WordBits-1:0] waddr_q;",
        "  logic [31:0]       wdata_q;",
        "  logic [3:0]        wstrb_q;",
        "  logic [1:0]        bresp_q;",
        "  logic              wr_fire;",
        "  logic              wr_mapped;",
        "",
        "  assign s_axi_awready_o = !aw_held_q && !bvalid_q;",
        "  assign s_axi_wready_o  = !w_held_q && !bvalid_q;",
        "  assign s_axi_bvalid_o  = bvalid_q;",
        "  assign s_axi_bresp_o   = bresp_q;",
        "  assign wr_fire = aw_held_q && w_held_q && !bvalid_q;",
        "",
        "  always_ff @(posedge clk_i) begin",
        "    if (rst_i) begin",
        "      aw_held_q <= 1'b0;",
        "      w_held_q  <= 1'b0;",
        "      bvalid_q  <= 1'b0;",
        "      waddr_q   <= '0;",
        "      wdata_q   <= '0;",
        "      wstrb_q   <= '0;",
        "      bresp_q   <= RespOkay;",
        "    end else begin",
        "      if (s_axi_awvalid_i && s_axi_awready_o) begin",
        "        aw_held_q <= 1'b1;",
        f"        waddr_q   <= s_axi_awaddr_i[{aw - 1}:2];",
        "      end",
        "      if (s_axi_wvalid_i && s_axi_wready_o) begin",
        "        w_held_q <= 1'b1;",
        "        wdata_q  <= s_axi_wdata_i;",
        "        wstrb_q  <= s_axi_wstrb_i;",
        "      end",
        "      if (wr_fire) begin",
        "        aw_held_q <= 1'b0;",
        "        w_held_q  <= 1'b0;",
        "        bvalid_q  <= 1'b1;",
        "        bresp_q   <= wr_mapped ? RespOkay : RespSlvErr;",
        "      end else if (bvalid_q && s_axi_bready_i) begin",
        "        bvalid_q <= 1'b0;",
        "      end",
        "    end",
        "  end",
        "",
    ]


def sv_write_decode(d):
    words = ", ".join(f"Word{camel(r.name)}" for r in d.regs)
    return [
        "  always_comb begin",
        "    unique case (waddr_q)",
        f"      {words}: wr_mapped = 1'b1;",
        "      default: wr_mapped = 1'b0;",
        "    endcase",
        "  end",
        "",
        "  // Byte lanes of R/W words follow WSTRB.",
        "  logic [31:0] wmask;",
        "  assign wmask = {{8{wstrb_q[3]}}, {8{wstrb_q[2]}}, {8{wstrb_q[1]}}, {8{wstrb_q[0]}}};",
        "",
    ]


def sv_read_channel(d):
    return [
        "  // Read channel: one outstanding read; clear-on-read side effects happen when the address is taken.",
        "  logic        rvalid_q;",
        "  logic [31:0] rdata_q;",
        "  logic [1:0]  rresp_q;",
        "  logic        rd_fire;",
        "  logic [WordBits-1:0] raddr;",
        "  logic [31:0] rd_value;",
        "  logic        rd_mapped;",
        "  assign s_axi_arready_o = !rvalid_q;",
        "  assign s_axi_rvalid_o  = rvalid_q;",
        "  assign s_axi_rdata_o   = rdata_q;",
        "  assign s_axi_rresp_o   = rresp_q;",
        "  assign rd_fire = s_axi_arvalid_i && !rvalid_q;",
        f"  assign raddr   = s_axi_araddr_i[{d.addr_width - 1}:2];",
        "",
    ]


def sv_control(d):
    return [
        "  // Control state.",
        "  logic ap_start_q, ap_done_q, ap_ready_q, auto_restart_q, gie_q;",
        "  logic [1:0] ier_q, isr_q;",
        "  logic wr_ctrl, wr_gie, wr_ier, wr_isr, rd_ctrl;",
        "  assign wr_ctrl = wr_fire && waddr_q == WordCtrl;",
        "  assign wr_gie  = wr_fire && waddr_q == WordGie;",
        "  assign wr_ier  = wr_fire && waddr_q == WordIer;",
        "  assign wr_isr  = wr_fire && waddr_q == WordIsr;",
        "  assign rd_ctrl = rd_fire && raddr == WordCtrl;",
        "",
        "  always_ff @(posedge clk_i) begin",
        "    if (rst_i) begin",
        "      ap_start_q     <= 1'b0;",
        "      ap_done_q      <= 1'b0;",
        "      ap_ready_q     <= 1'b0;",
        "      auto_restart_q <= 1'b0;",
        "      gie_q          <= 1'b0;",
        "      ier_q          <= 2'b00;",
        "      isr_q          <= 2'b00;",
        "    end else begin",
        "      // ap_start: set by software, cleared by the core's ready handshake unless auto_restart holds it.",
        "      if (wr_ctrl && wstrb_q[0] && wdata_q[0]) ap_start_q <= 1'b1;",
        "      else if (ap_ready_i && !auto_restart_q) ap_start_q <= 1'b0;",
        "      if (wr_ctrl && wstrb_q[0]) auto_restart_q <= wdata_q[7];",
        "      // done/ready are sticky until CTRL is read (a poller must latch what it read).",
        "      if (ap_done_i) ap_done_q <= 1'b1;",
        "      else if (rd_ctrl) ap_done_q <= 1'b0;",
        "      if (ap_ready_i) ap_ready_q <= 1'b1;",
        "      else if (rd_ctrl) ap_ready_q <= 1'b0;",
        "      if (wr_gie && wstrb_q[0]) gie_q <= wdata_q[0];",
        "      if (wr_ier && wstrb_q[0]) ier_q <= wdata_q[1:0];",
        "      for (int i = 0; i < 2; i++) begin",
        "        if ((i == 0 ? ap_done_i : ap_ready_i) && ier_q[i]) isr_q[i] <= 1'b1;",
        "        else if (wr_isr && wstrb_q[0] && wdata_q[i]) isr_q[i] <= !isr_q[i];",
        "      end",
        "    end",
        "  end",
        "  assign ap_start_o  = ap_start_q;",
        "  assign interrupt_o = gie_q && |(ier_q & isr_q);",
        "",
    ]


def sv_arg_registers(d):
    L = []
    for r in d.regs:
        if r.kind == "in":
            L += sv_in_register(r)
        elif r.kind == "out":
            L += sv_out_register(r)
    return L


def sv_in_register(r):
    n = r.name
    L = [f"  // {n}: R/W argument",
         f"  logic [31:0] {n}_q;",
         "  always_ff @(posedge clk_i) begin",
         f"    if (rst_i) {n}_q <= 32'd{r.reset};",
         f"    else if (wr_fire && waddr_q == Word{camel(n)}) {n}_q <= ({n}_q & ~wmask) | (wdata_q & wmask);",
         "  end",
         f"  assign {n}_o = {n}_q[{r.width - 1}:0];"]
    if r.width < 32:
        L += [f"  logic unused_{n}_hi;",
              f"  assign unused_{n}_hi = ^{n}_q[31:{r.width}];"]
    L.append("")
    return L


def sv_out_register(r):
    n = r.name
    return [f"  // {n}: read-only output with a valid bit (clear on read of its control word)",
            f"  logic [{r.width - 1}:0] {n}_q;",
            f"  logic {n}_vld_q;",
            "  always_ff @(posedge clk_i) begin",
            "    if (rst_i) begin",
            f"      {n}_q     <= '0;",
            f"      {n}_vld_q <= 1'b0;",
            "    end else begin",
            f"      if ({n}_vld_i) {n}_q <= {n}_i;",
            f"      if ({n}_vld_i) {n}_vld_q <= 1'b1;",
            f"      else if (rd_fire && raddr == Word{camel(n)}Ctrl) {n}_vld_q <= 1'b0;",
            "    end",
            "  end",
            ""]


def sv_read_value(r):
    """What the read mux returns for register r."""
    fixed = {
        "ctrl": "{24'd0, auto_restart_q, 3'd0, ap_ready_q, ap_idle_i, ap_done_q, ap_start_q}",
        "gie": "{31'd0, gie_q}",
        "ier": "{30'd0, ier_q}",
        "isr": "{30'd0, isr_q}",
    }
    if r.kind in fixed:
        return fixed[r.kind]
    if r.kind == "in":
        return f"{r.name}_q"
    if r.kind == "out":
        return f"32'({r.name}_q)"
    if r.kind == "out_ctrl":
        return f"{{31'd0, {r.arg}_vld_q}}"
    if r.kind == "const":
        return f"32'h{r.value:08X}"
    if r.kind == "param":
        return f"32'({r.param})"
    raise AssertionError(r.kind)


def sv_read_mux(d):
    L = ["  always_comb begin",
         "    rd_value  = '0;",
         "    rd_mapped = 1'b1;",
         "    unique case (raddr)"]
    for r in d.regs:
        L.append(f"      Word{camel(r.name)}: rd_value = {sv_read_value(r)};")
    L += ["      default: rd_mapped = 1'b0;",
          "    endcase",
          "  end",
          ""]
    return L


def sv_read_response(d):
    return [
        "  always_ff @(posedge clk_i) begin",
        "    if (rst_i) begin",
        "      rvalid_q <= 1'b0;",
        "      rdata_q  <= '0;",
        "      rresp_q  <= RespOkay;",
        "    end else if (rd_fire) begin",
        "      rvalid_q <= 1'b1;",
        "      rdata_q  <= rd_value;",
        "      rresp_q  <= rd_mapped ? RespOkay : RespSlvErr;",
        "    end else if (rvalid_q && s_axi_rready_i) begin",
        "      rvalid_q <= 1'b0;",
        "    end",
        "  end",
        "",
        "  // The two low address bits select a byte lane, which a 32-bit register block does not use.",
        "  logic unused_addr_lsbs;",
        "  assign unused_addr_lsbs = ^{s_axi_awaddr_i[1:0], s_axi_araddr_i[1:0]};",
        "",
    ]


def sv_module_end():
    return ["endmodule"]


# ----------------------------------------------------------------------------------------------------- C++
def cxx_namespace_open(d):
    # Nested namespaces spelled out: C++14.
    return ["namespace covis {", "namespace regs {", f"namespace {d.name} {{"]


def cxx_namespace_close(d):
    return [f"}}  // namespace {d.name}", "}  // namespace regs", "}  // namespace covis"]


def gen_consts_header(d):
    """The facts as C++14 constexpr values: the HLS kernels include this (Vitis HLS compiles C++14, so no inline
    variables; namespace-scope constexpr has internal linkage, one copy per translation unit)."""
    L = ["#pragma once", generated_banner(d, f"Constants of {d.top}")]
    if d.summary:
        L.append(f"// {d.summary}")
    L += ["// C++14: the HLS kernels include it; regs/" + f"{d.name}_regs.h adds the address map.", "",
          "#include <cstdint>", ""]
    L += cxx_namespace_open(d)
    L.append("")
    sections = {"width": "Argument widths and fields.", "field": "Argument widths and fields.",
                "param": "RTL parameters (defaults; the instance's value is readable where a register exists).",
                "constant": "Constants."}
    section = None
    for f in (f for f in d.facts if f.cxx):
        if sections[f.group] != section:
            section = sections[f.group]
            L += ([""] if L[-1] else []) + ["// " + section]
        L.append(f"constexpr {f.cxx_type} {f.cxx_name} = {f.cxx_literal()};  // {f.desc}".rstrip())
    L.append("")
    L += cxx_namespace_close(d)
    return "\n".join(L) + "\n"


def gen_header(d):
    L = ["#pragma once", generated_banner(d, f"Register map of {d.top}")]
    if d.summary:
        L.append(f"// {d.summary}")
    L += ["", "#include <cstdint>", "",
          f"#include \"{d.name}_consts.h\"  // field masks, parameter defaults, constants", "",
          f"namespace covis::regs::{d.name} {{", ""]
    L += cxx_identity(d)
    L += cxx_offsets(d)
    L += cxx_control_bits()
    L += cxx_register_table(d)
    L += [f"}}  // namespace covis::regs::{d.name}"]
    return "\n".join(L) + "\n"


def cxx_identity(d):
    return [f"inline constexpr uint32_t kAddressSpan = 0x{d.span:X};  // bytes of the AXI4-Lite window in use",
            f"inline constexpr unsigned kAddressBits = {d.addr_width};",
            f"inline constexpr uint32_t kIdValue = 0x{d.id:08X};",
            f"inline constexpr uint32_t kVersionValue = 0x{d.version:08X};",
            f"inline constexpr uint32_t kVersionMajor = {d.version >> 16};",
            ""]


def cxx_offsets(d):
    L = ["// Offsets."]
    for r in d.regs:
        L.append(f"inline constexpr uint32_t k{camel(r.name)} = 0x{r.offset:02X};  // {r.access}: {r.desc}")
    L.append("")
    return L


def cxx_control_bits():
    return ["// CTRL, IER/ISR bits (ap_ctrl_hs).",
            "inline constexpr uint32_t kCtrlStart = 1u << 0;",
            "inline constexpr uint32_t kCtrlDone = 1u << 1;  // clear on read",
            "inline constexpr uint32_t kCtrlIdle = 1u << 2;",
            "inline constexpr uint32_t kCtrlReady = 1u << 3;  // clear on read",
            "inline constexpr uint32_t kCtrlAutoRestart = 1u << 7;",
            "inline constexpr uint32_t kIrqDone = 1u << 0;",
            "inline constexpr uint32_t kIrqReady = 1u << 1;",
            "inline constexpr uint32_t kOutValid = 1u << 0;  // bit 0 of an output's control word",
            ""]


def cxx_register_table(d):
    amap = {"RW": "kReadWrite", "RO": "kReadOnly", "RO/COR": "kReadOnlyClearOnRead", "mixed": "kMixed",
            "RW/TOW": "kToggleOnWrite"}
    L = ["enum class Access { kReadWrite, kReadOnly, kReadOnlyClearOnRead, kMixed, kToggleOnWrite };",
         "struct RegisterInfo {",
         "  const char* name;",
         "  uint32_t offset;",
         "  Access access;",
         "};",
         "// Every mapped word, in address order (tests walk it; anything else answers SLVERR).",
         "inline constexpr RegisterInfo kRegisters[] = {"]
    for r in d.regs:
        L.append(f"    {{\"{r.name}\", 0x{r.offset:02X}, Access::{amap[r.access]}}},")
    L += ["};", ""]
    return L


# ---------------------------------------------------------------------------------------------------- docs
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def repo_path(path):
    """The description's path from the repository root (several IPs can live in one hw/ip/<ip> folder, so the
    kernel name does not tell the folder); a file outside the repository keeps the path it was given."""
    rel = os.path.relpath(os.path.abspath(path), REPO_ROOT)
    return path if rel.startswith("..") else rel


def doc_row(cells):
    return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"


def gen_doc_table(d):
    src = repo_path(d.path)
    L = [f"<!-- generated by hw/util/regtool.py from {src}; "
         f"regenerate with: python3 hw/util/regtool.py {src} --doc docs/kernels/{d.name}.md -->",
         ""]
    L += doc_register_table(d)
    L += doc_constant_table(d)
    return "\n".join(L) + "\n"


def doc_register_table(d):
    L = [f"AXI4-Lite, 32-bit data, {d.addr_width}-bit address ({d.span} bytes used). Mapped addresses answer OKAY "
         "(writes to read-only words are ignored); unmapped addresses read 0 and answer SLVERR.",
         "",
         "| offset | name | access | bits | reset / value | description |",
         "|---|---|---|---|---|---|"]
    for r in d.regs:
        L += doc_ctrl_rows(r) if r.kind == "ctrl" else doc_register_rows(d, r)
    return L


def doc_ctrl_rows(r):
    return [doc_row((f"0x{r.offset:02X}", "CTRL", "mixed", "", "0x4 when idle", r.desc)),
            doc_row(("", "&nbsp;&nbsp;ap_start", "R/W", "0", "0", "write 1 to start; cleared when the core takes it "
                     "(kept while auto_restart is set)")),
            doc_row(("", "&nbsp;&nbsp;ap_done", "R/COR", "1", "0", "set at the end of a run, cleared by reading CTRL")),
            doc_row(("", "&nbsp;&nbsp;ap_idle", "R", "2", "1", "core is not running")),
            doc_row(("", "&nbsp;&nbsp;ap_ready", "R/COR", "3", "0",
                     "core can take new arguments, cleared by reading CTRL")),
            doc_row(("", "&nbsp;&nbsp;auto_restart", "R/W", "7", "0", "restart automatically after each run"))]


def doc_register_rows(d, r):
    if r.kind == "const":
        val = f"0x{r.value:08X}"
    elif r.kind == "param":
        p = next(p for p in d.params if p["name"] == r.param)
        val = f"{r.param} (default {p['default']})"
    elif r.kind == "in":
        val = f"{r.reset}"
    else:
        val = "0"
    bits = f"{r.width - 1}:0" if r.width > 1 else "0"
    if r.kind == "gie":
        bits = "0"
    if r.kind in ("ier", "isr"):
        bits = "1:0"
    if r.kind in ("const", "param"):
        bits = "31:0"
    L = [doc_row((f"0x{r.offset:02X}", r.name.upper(), r.access, bits, val, r.desc))]
    for f in r.fields:
        fb = str(f["lsb"]) if f["bits"] == 1 else f"{f['lsb'] + f['bits'] - 1}:{f['lsb']}"
        L.append(doc_row(("", "&nbsp;&nbsp;" + f["name"], "", fb, "", f["desc"])))
    return L


def doc_constant_table(d):
    facts = [f for f in d.facts if f.group in ("param", "constant")]
    if not facts:
        return []
    L = ["",
         f"Build parameters and constants: SystemVerilog `{d.name}_reg_pkg::<Name>` (package of the generated "
         f"`{d.name}_reg_top.sv`), C++ `covis::regs::{d.name}::k<Name>` (`regs/{d.name}_consts.h`, C++14, included "
         f"by `regs/{d.name}_regs.h`). A field's mask is `<Reg><Field>` / `k<Reg><Field>` the same way.",
         "",
         "| name | value | SystemVerilog | C++ | description |",
         "|---|---|---|---|---|"]
    for f in facts:
        if f.group == "param":
            name, value = f.name[:-len("_DEFAULT")] + " (parameter)", f"{f.doc_literal()} (default)"
        else:
            name, value = f.name, f.doc_literal()
        L.append(doc_row((name, value, f"`{f.sv_name}`", f"`{f.cxx_name}`", f.desc)))
    return L


def splice_doc(text, table, doc_path):
    b = text.find(BEGIN_MARK)
    e = text.find(END_MARK)
    if b < 0 or e < 0 or e < b:
        raise DescError(f"{doc_path}: needs the markers '{BEGIN_MARK}' and '{END_MARK}' (in that order)")
    return text[:b + len(BEGIN_MARK)] + "\n" + table + text[e:]


# ------------------------------------------------------------------------------------------------ command line
def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except OSError:
        pass
    try:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as e:
        raise DescError(f"{path}: cannot write: {e.strerror}")


def parse_args(argv):
    ap = argparse.ArgumentParser(description="Generate a register block and package, C++ constants and a doc table "
                                             "from a <kernel>.regs.json description (format: see this file's header).")
    ap.add_argument("desc", help="hw/ip/<kernel>/data/<kernel>.regs.json")
    ap.add_argument("--sv-out", metavar="DIR", help="write DIR/<name>_reg_top.sv (package and register block)")
    ap.add_argument("--header-out", metavar="DIR", help="write DIR/<name>_consts.h and DIR/<name>_regs.h")
    ap.add_argument("--doc", metavar="FILE", help="markdown file with the BEGIN/END REGISTERS markers")
    ap.add_argument("--check", action="store_true", help="with --doc: fail if FILE's tables are stale")
    ap.add_argument("--print-map", action="store_true", help="print 'offset name access' lines")
    args = ap.parse_args(argv)
    if args.check and not args.doc:
        ap.error("--check needs --doc")
    return args


def update_doc(d, args):
    """Rewrites (or with --check compares) the doc's tables; returns the exit status."""
    try:
        with open(args.doc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise DescError(f"{args.doc}: cannot read: {e.strerror}")
    new = splice_doc(text, gen_doc_table(d), args.doc)
    if not args.check:
        write_if_changed(args.doc, new)
    elif new != text:
        print(f"regtool: {args.doc} has a stale register table for {args.desc}; run: "
              f"python3 hw/util/regtool.py {args.desc} --doc {args.doc}", file=sys.stderr)
        return 1
    return 0


def main(argv):
    args = parse_args(argv)
    status = 0
    try:
        d = Desc(args.desc)
        if args.sv_out:
            write_if_changed(os.path.join(args.sv_out, f"{d.name}_reg_top.sv"), gen_sv(d))
        if args.header_out:
            write_if_changed(os.path.join(args.header_out, f"{d.name}_consts.h"), gen_consts_header(d))
            write_if_changed(os.path.join(args.header_out, f"{d.name}_regs.h"), gen_header(d))
        if args.doc:
            status = update_doc(d, args)
        if args.print_map:
            for r in d.regs:
                print(f"0x{r.offset:02X} {r.name} {r.access}")
    except DescError as e:
        print(f"regtool: {e}", file=sys.stderr)
        return 2
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
