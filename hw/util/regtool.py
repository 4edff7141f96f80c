#!/usr/bin/env python3
"""regtool: one register description per accelerator -> RTL register block, C++ constants, doc table.

Usage:
  regtool.py DESC.regs.json --sv-out DIR        writes DIR/<name>_reg_top.sv
  regtool.py DESC.regs.json --header-out DIR    writes DIR/<name>_regs.h
  regtool.py DESC.regs.json --doc FILE          rewrites the table between the markers in FILE
  regtool.py DESC.regs.json --doc FILE --check  exits 1 if the table in FILE is not what --doc would write
  regtool.py DESC.regs.json --print-map         prints offset/name/access lines (for scripts)

The options combine; errors in the description exit 2 with a message naming the file and the field.

Register description format (JSON, one object)
----------------------------------------------
{
  "name": "fast",                   # kernel name: [a-z][a-z0-9_]*; module <name>_reg_top, namespace
                                    # covis::regs::<name>, header <name>_regs.h
  "top": "fast_accel",              # the accelerator's top module / HLS top function (documentation only)
  "summary": "one line",            # goes into the headers of the generated files
  "id": "0x46415354",               # value of the read-only ID register (number or "0x..." string)
  "version": "0x00010000",          # value of the read-only VERSION register (major<<16 | minor<<8 | patch)
  "params": [                       # SystemVerilog parameters of the IP; each becomes a parameter of the
    {"name": "MAX_WIDTH",           #   register block and, unless "register": false, a read-only register
     "default": 2048,               #   holding the parameter's value (so software reads the build's limit);
     "width": 32,                   #   the header gets k<Name>Default
     "desc": "..."}
  ],
  "constants": [                    # compile-time facts for software (header only, no register)
    {"name": "MAX_HEIGHT", "value": 4095, "desc": "..."}
  ],
  "args": [                         # scalar arguments in HLS order, from 0x10, one every 8 bytes
    {"name": "width",               #   [a-z][a-z0-9_]*
     "dir": "in",                   #   "in": read/write, drives <name>_o of the register block;
                                    #   "out": read-only, loaded from <name>_i when <name>_vld_i is high; the word
                                    #   at offset+4 carries bit 0 = <name>_ap_vld, cleared when that word is read
     "width": 32,                   #   1..32 data bits (Vitis places wider scalars in two words: not supported)
     "reset": 0,                    #   reset value (in only; default 0)
     "desc": "...",
     "fields": [                    #   optional named bits / bit ranges (header masks and doc rows)
       {"name": "bad_width", "lsb": 0, "bits": 1, "desc": "..."}
     ]}
  ],
  "registers": [                    # further read-only constant registers after ID, VERSION and the params
    {"name": "features", "value": "0x1", "desc": "..."}
  ]
}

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
import json
import os
import re
import sys

CTRL, GIE, IER, ISR = 0x00, 0x04, 0x08, 0x0C
ARG_BASE = 0x10
STRIDE = 8
BEGIN_MARK = "<!-- BEGIN REGISTERS -->"
END_MARK = "<!-- END REGISTERS -->"
NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
PARAM_RE = re.compile(r"^[A-Z][A-Z0-9_]*$")


class DescError(Exception):
    pass


def camel(name):
    return "".join(p[:1].upper() + p[1:].lower() for p in re.split(r"_+", name) if p)


def parse_int(value, where):
    if isinstance(value, bool):
        raise DescError(f"{where}: expected a number, got {value!r}")
    if isinstance(value, int):
        return value
    if isinstance(value, str):
        try:
            return int(value, 0)
        except ValueError:
            pass
    raise DescError(f"{where}: expected a number or a '0x...' string, got {value!r}")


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


class Desc:
    def __init__(self, path):
        self.path = path
        try:
            with open(path, encoding="utf-8") as f:
                raw = json.load(f)
        except OSError as e:
            raise DescError(f"{path}: cannot read: {e.strerror}")
        except json.JSONDecodeError as e:
            raise DescError(f"{path}: not valid JSON: {e}")
        if not isinstance(raw, dict):
            raise DescError(f"{path}: the description must be a JSON object")
        known = {"name", "top", "summary", "id", "version", "params", "constants", "args", "registers"}
        for k in raw:
            if k not in known:
                raise DescError(f"{path}: unknown key '{k}' (known: {', '.join(sorted(known))})")
        for k in ("name", "id", "version", "args"):
            if k not in raw:
                raise DescError(f"{path}: missing key '{k}'")
        self.name = raw["name"]
        if not isinstance(self.name, str) or not NAME_RE.match(self.name):
            raise DescError(f"{path}: name {self.name!r} must match [a-z][a-z0-9_]*")
        self.top = raw.get("top", self.name + "_accel")
        self.summary = raw.get("summary", "")
        self.id = parse_int(raw["id"], f"{path}: id")
        self.version = parse_int(raw["version"], f"{path}: version")
        for what, v in (("id", self.id), ("version", self.version)):
            if not 0 <= v < 2**32:
                raise DescError(f"{path}: {what} 0x{v:x} does not fit 32 bits")
        self.params = []
        for i, p in enumerate(raw.get("params", [])):
            where = f"{path}: params[{i}]"
            self._keys(p, where, {"name", "default", "width", "desc", "register"})
            if not isinstance(p.get("name"), str) or not PARAM_RE.match(p["name"]):
                raise DescError(f"{where}: name must match [A-Z][A-Z0-9_]*")
            if "default" not in p:
                raise DescError(f"{where}: missing 'default'")
            self.params.append({"name": p["name"], "default": parse_int(p["default"], where + ".default"),
                                "width": parse_int(p.get("width", 32), where + ".width"),
                                "desc": p.get("desc", ""), "register": bool(p.get("register", True))})
        self.constants = []
        for i, c in enumerate(raw.get("constants", [])):
            where = f"{path}: constants[{i}]"
            self._keys(c, where, {"name", "value", "desc"})
            if not isinstance(c.get("name"), str) or not PARAM_RE.match(c["name"]):
                raise DescError(f"{where}: name must match [A-Z][A-Z0-9_]*")
            self.constants.append({"name": c["name"], "value": parse_int(c.get("value"), where + ".value"),
                                   "desc": c.get("desc", "")})
        self.regs = [
            Reg("ctrl", CTRL, "mixed", "ctrl", "ap_ctrl_hs control: start, done, idle, ready, auto_restart"),
            Reg("gie", GIE, "RW", "gie", "global interrupt enable (bit 0)"),
            Reg("ier", IER, "RW", "ier", "interrupt enable: bit 0 done, bit 1 ready"),
            Reg("isr", ISR, "RW/TOW", "isr", "interrupt status: bit 0 done, bit 1 ready; write 1 to toggle"),
        ]
        self.args = []
        pos = ARG_BASE
        if not isinstance(raw["args"], list):
            raise DescError(f"{path}: args must be a list")
        for i, a in enumerate(raw["args"]):
            where = f"{path}: args[{i}]"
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
            if d == "in":
                self.regs.append(Reg(name, pos, "RW", "in", a.get("desc", ""), width, reset, fields=fields))
            else:
                self.regs.append(Reg(name, pos, "RO", "out", a.get("desc", ""), width, fields=fields))
                self.regs.append(Reg(name + "_ctrl", pos + 4, "RO/COR", "out_ctrl",
                                     f"bit 0: {name}_ap_vld, set when the core writes {name}, cleared on read",
                                     1, arg=name))
            self.args.append({"name": name, "dir": d, "width": width, "offset": pos})
            pos += STRIDE
        pos = self._place({}, pos, path)
        self.regs.append(Reg("id", pos, "RO", "const", "IP identifier; a driver refuses any other value",
                             value=self.id))
        pos += STRIDE
        self.regs.append(Reg("version", pos, "RO", "const",
                             "register-map version (major << 16 | minor << 8 | patch); a driver refuses another "
                             "major", value=self.version))
        pos += STRIDE
        for p in self.params:
            if p["register"]:
                self.regs.append(Reg(p["name"].lower(), pos, "RO", "param",
                                     f"value of the RTL parameter {p['name']} this instance was built with",
                                     p["width"], param=p["name"]))
                pos += STRIDE
        for i, r in enumerate(raw.get("registers", [])):
            where = f"{path}: registers[{i}]"
            self._keys(r, where, {"name", "value", "desc", "offset"})
            if not isinstance(r.get("name"), str) or not NAME_RE.match(r["name"]):
                raise DescError(f"{where}: name must match [a-z][a-z0-9_]*")
            pos = self._place(r, pos, where)
            value = parse_int(r.get("value"), where + ".value")
            if not 0 <= value < 2**32:
                raise DescError(f"{where}: value does not fit 32 bits")
            self.regs.append(Reg(r["name"], pos, "RO", "const", r.get("desc", ""), value=value))
            pos += STRIDE
        seen = {}
        for r in self.regs:
            if r.name in seen:
                raise DescError(f"{path}: register name '{r.name}' used twice")
            seen[r.name] = r
        self.span = max(r.offset for r in self.regs) + 4
        self.addr_width = max(4, (self.span - 1).bit_length())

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

    @staticmethod
    def _fields(fields, width, where):
        out = []
        used = 0
        if not isinstance(fields, list):
            raise DescError(f"{where}: fields must be a list")
        for j, f in enumerate(fields):
            fw = f"{where}.fields[{j}]"
            Desc._keys(f, fw, {"name", "lsb", "bits", "desc"})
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
            out.append({"name": f["name"], "lsb": lsb, "bits": bits, "desc": f.get("desc", "")})
        return out


# ----------------------------------------------------------------------------------------------- SystemVerilog
def gen_sv(d):
    aw = d.addr_width
    L = []
    w = L.append
    w(f"// {d.name}_reg_top: AXI4-Lite register block of {d.top}.")
    w(f"// GENERATED by hw/util/regtool.py from {os.path.basename(d.path)}; do not edit.")
    if d.summary:
        w(f"// {d.summary}")
    w("// ap_ctrl_hs control at 0x00..0x0C; arguments from 0x10; unmapped addresses answer SLVERR.")
    w("")
    params = ",\n".join(f"  parameter int unsigned {p['name']} = {p['default']}" for p in d.params)
    w(f"module {d.name}_reg_top" + (f" #(\n{params}\n)" if params else "") + " (")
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
    body = []
    for i, p in enumerate(ports):
        if p.startswith("//"):
            body.append("  " + p)
            continue
        last = all(q.startswith("//") for q in ports[i + 1:])
        body.append("  " + p + ("" if last else ","))
    L.extend(body)
    w(");")
    w("")
    w("  localparam logic [1:0] RespOkay   = 2'b00;")
    w("  localparam logic [1:0] RespSlvErr = 2'b10;")
    w("")
    w(f"  localparam int unsigned WordBits = {aw - 2};")
    for r in d.regs:
        w(f"  localparam logic [WordBits-1:0] Word{camel(r.name)} = {aw - 2}'d{r.offset // 4};  // 0x{r.offset:02X}")
    w("")
    w("  // Write channel: address and data may arrive in either order; the response waits for both.")
    w("  logic              aw_held_q, w_held_q, bvalid_q;")
    w("  logic [WordBits-1:0] waddr_q;")
    w("  logic [31:0]       wdata_q;")
    w("  logic [3:0]        wstrb_q;")
    w("  logic [1:0]        bresp_q;")
    w("  logic              wr_fire;")
    w("  logic              wr_mapped;")
    w("")
    w("  assign s_axi_awready_o = !aw_held_q && !bvalid_q;")
    w("  assign s_axi_wready_o  = !w_held_q && !bvalid_q;")
    w("  assign s_axi_bvalid_o  = bvalid_q;")
    w("  assign s_axi_bresp_o   = bresp_q;")
    w("  assign wr_fire = aw_held_q && w_held_q && !bvalid_q;")
    w("")
    w("  always_ff @(posedge clk_i) begin")
    w("    if (rst_i) begin")
    w("      aw_held_q <= 1'b0;")
    w("      w_held_q  <= 1'b0;")
    w("      bvalid_q  <= 1'b0;")
    w("      waddr_q   <= '0;")
    w("      wdata_q   <= '0;")
    w("      wstrb_q   <= '0;")
    w("      bresp_q   <= RespOkay;")
    w("    end else begin")
    w("      if (s_axi_awvalid_i && s_axi_awready_o) begin")
    w("        aw_held_q <= 1'b1;")
    w(f"        waddr_q   <= s_axi_awaddr_i[{aw - 1}:2];")
    w("      end")
    w("      if (s_axi_wvalid_i && s_axi_wready_o) begin")
    w("        w_held_q <= 1'b1;")
    w("        wdata_q  <= s_axi_wdata_i;")
    w("        wstrb_q  <= s_axi_wstrb_i;")
    w("      end")
    w("      if (wr_fire) begin")
    w("        aw_held_q <= 1'b0;")
    w("        w_held_q  <= 1'b0;")
    w("        bvalid_q  <= 1'b1;")
    w("        bresp_q   <= wr_mapped ? RespOkay : RespSlvErr;")
    w("      end else if (bvalid_q && s_axi_bready_i) begin")
    w("        bvalid_q <= 1'b0;")
    w("      end")
    w("    end")
    w("  end")
    w("")
    w("  always_comb begin")
    w("    unique case (waddr_q)")
    words = ", ".join(f"Word{camel(r.name)}" for r in d.regs)
    w(f"      {words}: wr_mapped = 1'b1;")
    w("      default: wr_mapped = 1'b0;")
    w("    endcase")
    w("  end")
    w("")
    w("  // Byte lanes of R/W words follow WSTRB.")
    w("  logic [31:0] wmask;")
    w("  assign wmask = {{8{wstrb_q[3]}}, {8{wstrb_q[2]}}, {8{wstrb_q[1]}}, {8{wstrb_q[0]}}};")
    w("")
    w("  // Read channel: one outstanding read; clear-on-read side effects happen when the address is taken.")
    w("  logic        rvalid_q;")
    w("  logic [31:0] rdata_q;")
    w("  logic [1:0]  rresp_q;")
    w("  logic        rd_fire;")
    w("  logic [WordBits-1:0] raddr;")
    w("  logic [31:0] rd_value;")
    w("  logic        rd_mapped;")
    w("  assign s_axi_arready_o = !rvalid_q;")
    w("  assign s_axi_rvalid_o  = rvalid_q;")
    w("  assign s_axi_rdata_o   = rdata_q;")
    w("  assign s_axi_rresp_o   = rresp_q;")
    w("  assign rd_fire = s_axi_arvalid_i && !rvalid_q;")
    w(f"  assign raddr   = s_axi_araddr_i[{aw - 1}:2];")
    w("")
    w("  // Control state.")
    w("  logic ap_start_q, ap_done_q, ap_ready_q, auto_restart_q, gie_q;")
    w("  logic [1:0] ier_q, isr_q;")
    w("  logic wr_ctrl, wr_gie, wr_ier, wr_isr, rd_ctrl;")
    w("  assign wr_ctrl = wr_fire && waddr_q == WordCtrl;")
    w("  assign wr_gie  = wr_fire && waddr_q == WordGie;")
    w("  assign wr_ier  = wr_fire && waddr_q == WordIer;")
    w("  assign wr_isr  = wr_fire && waddr_q == WordIsr;")
    w("  assign rd_ctrl = rd_fire && raddr == WordCtrl;")
    w("")
    w("  always_ff @(posedge clk_i) begin")
    w("    if (rst_i) begin")
    w("      ap_start_q     <= 1'b0;")
    w("      ap_done_q      <= 1'b0;")
    w("      ap_ready_q     <= 1'b0;")
    w("      auto_restart_q <= 1'b0;")
    w("      gie_q          <= 1'b0;")
    w("      ier_q          <= 2'b00;")
    w("      isr_q          <= 2'b00;")
    w("    end else begin")
    w("      // ap_start: set by software, cleared by the core's ready handshake unless auto_restart holds it.")
    w("      if (wr_ctrl && wstrb_q[0] && wdata_q[0]) ap_start_q <= 1'b1;")
    w("      else if (ap_ready_i && !auto_restart_q) ap_start_q <= 1'b0;")
    w("      if (wr_ctrl && wstrb_q[0]) auto_restart_q <= wdata_q[7];")
    w("      // done/ready are sticky until CTRL is read (a poller must latch what it read).")
    w("      if (ap_done_i) ap_done_q <= 1'b1;")
    w("      else if (rd_ctrl) ap_done_q <= 1'b0;")
    w("      if (ap_ready_i) ap_ready_q <= 1'b1;")
    w("      else if (rd_ctrl) ap_ready_q <= 1'b0;")
    w("      if (wr_gie && wstrb_q[0]) gie_q <= wdata_q[0];")
    w("      if (wr_ier && wstrb_q[0]) ier_q <= wdata_q[1:0];")
    w("      for (int i = 0; i < 2; i++) begin")
    w("        if ((i == 0 ? ap_done_i : ap_ready_i) && ier_q[i]) isr_q[i] <= 1'b1;")
    w("        else if (wr_isr && wstrb_q[0] && wdata_q[i]) isr_q[i] <= !isr_q[i];")
    w("      end")
    w("    end")
    w("  end")
    w("  assign ap_start_o  = ap_start_q;")
    w("  assign interrupt_o = gie_q && |(ier_q & isr_q);")
    w("")
    # in args
    for r in d.regs:
        if r.kind == "in":
            n = r.name
            w(f"  // {n}: R/W argument")
            w(f"  logic [31:0] {n}_q;")
            w("  always_ff @(posedge clk_i) begin")
            w(f"    if (rst_i) {n}_q <= 32'd{r.reset};")
            w(f"    else if (wr_fire && waddr_q == Word{camel(n)}) {n}_q <= ({n}_q & ~wmask) | (wdata_q & wmask);")
            w("  end")
            w(f"  assign {n}_o = {n}_q[{r.width - 1}:0];")
            if r.width < 32:
                w(f"  logic unused_{n}_hi;")
                w(f"  assign unused_{n}_hi = ^{n}_q[31:{r.width}];")
            w("")
        elif r.kind == "out":
            n = r.name
            w(f"  // {n}: read-only output with a valid bit (clear on read of its control word)")
            w(f"  logic [{r.width - 1}:0] {n}_q;")
            w(f"  logic {n}_vld_q;")
            w("  always_ff @(posedge clk_i) begin")
            w("    if (rst_i) begin")
            w(f"      {n}_q     <= '0;")
            w(f"      {n}_vld_q <= 1'b0;")
            w("    end else begin")
            w(f"      if ({n}_vld_i) {n}_q <= {n}_i;")
            w(f"      if ({n}_vld_i) {n}_vld_q <= 1'b1;")
            w(f"      else if (rd_fire && raddr == Word{camel(n)}Ctrl) {n}_vld_q <= 1'b0;")
            w("    end")
            w("  end")
            w("")
    w("  always_comb begin")
    w("    rd_value  = '0;")
    w("    rd_mapped = 1'b1;")
    w("    unique case (raddr)")
    for r in d.regs:
        cw = f"Word{camel(r.name)}"
        if r.kind == "ctrl":
            v = "{24'd0, auto_restart_q, 3'd0, ap_ready_q, ap_idle_i, ap_done_q, ap_start_q}"
        elif r.kind == "gie":
            v = "{31'd0, gie_q}"
        elif r.kind == "ier":
            v = "{30'd0, ier_q}"
        elif r.kind == "isr":
            v = "{30'd0, isr_q}"
        elif r.kind == "in":
            v = f"{r.name}_q"
        elif r.kind == "out":
            v = f"32'({r.name}_q)"
        elif r.kind == "out_ctrl":
            v = f"{{31'd0, {r.arg}_vld_q}}"
        elif r.kind == "const":
            v = f"32'h{r.value:08X}"
        elif r.kind == "param":
            v = f"32'({r.param})"
        else:
            raise AssertionError(r.kind)
        w(f"      {cw}: rd_value = {v};")
    w("      default: rd_mapped = 1'b0;")
    w("    endcase")
    w("  end")
    w("")
    w("  always_ff @(posedge clk_i) begin")
    w("    if (rst_i) begin")
    w("      rvalid_q <= 1'b0;")
    w("      rdata_q  <= '0;")
    w("      rresp_q  <= RespOkay;")
    w("    end else if (rd_fire) begin")
    w("      rvalid_q <= 1'b1;")
    w("      rdata_q  <= rd_value;")
    w("      rresp_q  <= rd_mapped ? RespOkay : RespSlvErr;")
    w("    end else if (rvalid_q && s_axi_rready_i) begin")
    w("      rvalid_q <= 1'b0;")
    w("    end")
    w("  end")
    w("")
    w("  // The two low address bits select a byte lane, which a 32-bit register block does not use.")
    w("  logic unused_addr_lsbs;")
    w("  assign unused_addr_lsbs = ^{s_axi_awaddr_i[1:0], s_axi_araddr_i[1:0]};")
    w("")
    w("endmodule")
    w("")
    return "\n".join(L)


# ----------------------------------------------------------------------------------------------------- C++
def gen_header(d):
    L = []
    w = L.append
    w("#pragma once")
    w(f"// Register map of {d.top}: GENERATED by hw/util/regtool.py from {os.path.basename(d.path)}; do not edit.")
    if d.summary:
        w(f"// {d.summary}")
    w("")
    w("#include <cstdint>")
    w("")
    w(f"namespace covis::regs::{d.name} {{")
    w("")
    w(f"inline constexpr uint32_t kAddressSpan = 0x{d.span:X};  // bytes of the AXI4-Lite window in use")
    w(f"inline constexpr unsigned kAddressBits = {d.addr_width};")
    w(f"inline constexpr uint32_t kIdValue = 0x{d.id:08X};")
    w(f"inline constexpr uint32_t kVersionValue = 0x{d.version:08X};")
    w(f"inline constexpr uint32_t kVersionMajor = {d.version >> 16};")
    w("")
    w("// Offsets.")
    for r in d.regs:
        w(f"inline constexpr uint32_t k{camel(r.name)} = 0x{r.offset:02X};  // {r.access}: {r.desc}")
    w("")
    w("// CTRL, IER/ISR bits (ap_ctrl_hs).")
    w("inline constexpr uint32_t kCtrlStart = 1u << 0;")
    w("inline constexpr uint32_t kCtrlDone = 1u << 1;  // clear on read")
    w("inline constexpr uint32_t kCtrlIdle = 1u << 2;")
    w("inline constexpr uint32_t kCtrlReady = 1u << 3;  // clear on read")
    w("inline constexpr uint32_t kCtrlAutoRestart = 1u << 7;")
    w("inline constexpr uint32_t kIrqDone = 1u << 0;")
    w("inline constexpr uint32_t kIrqReady = 1u << 1;")
    w("inline constexpr uint32_t kOutValid = 1u << 0;  // bit 0 of an output's control word")
    w("")
    has_fields = False
    for r in d.regs:
        if r.kind in ("in", "out"):
            w(f"inline constexpr unsigned k{camel(r.name)}Bits = {r.width};")
        for f in r.fields:
            if not has_fields:
                has_fields = True
            mask = ((1 << f["bits"]) - 1) << f["lsb"]
            w(f"inline constexpr uint32_t k{camel(r.name)}{camel(f['name'])} = 0x{mask:08X}u;  // {f['desc']}")
            if f["bits"] > 1:
                w(f"inline constexpr unsigned k{camel(r.name)}{camel(f['name'])}Shift = {f['lsb']};")
    w("")
    if d.params:
        w("// RTL parameters (defaults; the instance's value is readable where a register exists).")
        for p in d.params:
            w(f"inline constexpr uint32_t k{camel(p['name'])}Default = {p['default']};  // {p['desc']}")
        w("")
    if d.constants:
        w("// Constants.")
        for c in d.constants:
            w(f"inline constexpr uint32_t k{camel(c['name'])} = {c['value']};  // {c['desc']}")
        w("")
    w("enum class Access { kReadWrite, kReadOnly, kReadOnlyClearOnRead, kMixed, kToggleOnWrite };")
    w("struct RegisterInfo {")
    w("  const char* name;")
    w("  uint32_t offset;")
    w("  Access access;")
    w("};")
    amap = {"RW": "kReadWrite", "RO": "kReadOnly", "RO/COR": "kReadOnlyClearOnRead", "mixed": "kMixed",
            "RW/TOW": "kToggleOnWrite"}
    w("// Every mapped word, in address order (tests walk it; anything else answers SLVERR).")
    w("inline constexpr RegisterInfo kRegisters[] = {")
    for r in d.regs:
        w(f"    {{\"{r.name}\", 0x{r.offset:02X}, Access::{amap[r.access]}}},")
    w("};")
    w("")
    w(f"}}  // namespace covis::regs::{d.name}")
    w("")
    return "\n".join(L)


# ---------------------------------------------------------------------------------------------------- docs
REPO_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def repo_path(path):
    """The description's path from the repository root (several IPs can live in one hw/ip/<ip> folder, so the
    kernel name does not tell the folder); a file outside the repository keeps the path it was given."""
    rel = os.path.relpath(os.path.abspath(path), REPO_ROOT)
    return path if rel.startswith("..") else rel


def gen_doc_table(d):
    L = []
    w = L.append
    src = repo_path(d.path)
    w(f"<!-- generated by hw/util/regtool.py from {src}; "
      f"regenerate with: python3 hw/util/regtool.py {src} --doc docs/kernels/{d.name}.md -->")
    w("")
    w(f"AXI4-Lite, 32-bit data, {d.addr_width}-bit address ({d.span} bytes used). Mapped addresses answer OKAY "
      "(writes to read-only words are ignored); unmapped addresses read 0 and answer SLVERR.")
    w("")
    w("| offset | name | access | bits | reset / value | description |")
    w("|---|---|---|---|---|---|")

    def row(off, name, acc, bits, reset, desc):
        cells = [str(c).replace("|", "\\|") for c in (off, name, acc, bits, reset, desc)]
        w("| " + " | ".join(cells) + " |")

    for r in d.regs:
        off = f"0x{r.offset:02X}"
        if r.kind == "ctrl":
            row(off, "CTRL", "mixed", "", "0x4 when idle", r.desc)
            row("", "&nbsp;&nbsp;ap_start", "R/W", "0", "0", "write 1 to start; cleared when the core takes it "
                "(kept while auto_restart is set)")
            row("", "&nbsp;&nbsp;ap_done", "R/COR", "1", "0", "set at the end of a run, cleared by reading CTRL")
            row("", "&nbsp;&nbsp;ap_idle", "R", "2", "1", "core is not running")
            row("", "&nbsp;&nbsp;ap_ready", "R/COR", "3", "0", "core can take new arguments, cleared by reading CTRL")
            row("", "&nbsp;&nbsp;auto_restart", "R/W", "7", "0", "restart automatically after each run")
            continue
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
        if r.kind in ("ctrl", "gie"):
            bits = "0"
        if r.kind in ("ier", "isr"):
            bits = "1:0"
        if r.kind in ("const", "param"):
            bits = "31:0"
        row(off, r.name.upper(), r.access, bits, val, r.desc)
        for f in r.fields:
            fb = str(f["lsb"]) if f["bits"] == 1 else f"{f['lsb'] + f['bits'] - 1}:{f['lsb']}"
            row("", "&nbsp;&nbsp;" + f["name"], "", fb, "", f["desc"])
    return "\n".join(L) + "\n"


def splice_doc(text, table, doc_path):
    b = text.find(BEGIN_MARK)
    e = text.find(END_MARK)
    if b < 0 or e < 0 or e < b:
        raise DescError(f"{doc_path}: needs the markers '{BEGIN_MARK}' and '{END_MARK}' (in that order)")
    return text[:b + len(BEGIN_MARK)] + "\n" + table + text[e:]


def write_if_changed(path, text):
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    except OSError:
        pass
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main(argv):
    ap = argparse.ArgumentParser(description="Generate a register block, C++ constants and a doc table from "
                                             "a <kernel>.regs.json description (format: see this file's header).")
    ap.add_argument("desc", help="hw/ip/<kernel>/data/<kernel>.regs.json")
    ap.add_argument("--sv-out", metavar="DIR", help="write DIR/<name>_reg_top.sv")
    ap.add_argument("--header-out", metavar="DIR", help="write DIR/<name>_regs.h")
    ap.add_argument("--doc", metavar="FILE", help="markdown file with the BEGIN/END REGISTERS markers")
    ap.add_argument("--check", action="store_true", help="with --doc: fail if FILE's table is stale")
    ap.add_argument("--print-map", action="store_true", help="print 'offset name access' lines")
    args = ap.parse_args(argv)
    if args.check and not args.doc:
        ap.error("--check needs --doc")
    try:
        d = Desc(args.desc)
        if args.sv_out:
            write_if_changed(os.path.join(args.sv_out, f"{d.name}_reg_top.sv"), gen_sv(d))
        if args.header_out:
            write_if_changed(os.path.join(args.header_out, f"{d.name}_regs.h"), gen_header(d))
        if args.doc:
            try:
                with open(args.doc, encoding="utf-8") as f:
                    text = f.read()
            except OSError as e:
                raise DescError(f"{args.doc}: cannot read: {e.strerror}")
            new = splice_doc(text, gen_doc_table(d), args.doc)
            if args.check:
                if new != text:
                    print(f"regtool: {args.doc} has a stale register table for {args.desc}; run: "
                          f"python3 hw/util/regtool.py {args.desc} --doc {args.doc}", file=sys.stderr)
                    return 1
            else:
                write_if_changed(args.doc, new)
        if args.print_map:
            for r in d.regs:
                print(f"0x{r.offset:02X} {r.name} {r.access}")
    except DescError as e:
        print(f"regtool: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
