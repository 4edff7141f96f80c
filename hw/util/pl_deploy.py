#!/usr/bin/env python3
"""pl_deploy: one description of the PL's slots -> the device-tree overlay and the block design's slot Tcl.

Usage:
  pl_deploy.py hw/top/deploy/covis_pl.json --write   rewrites covis-pl.dtso and covis_pl_slots.tcl beside the JSON
  pl_deploy.py hw/top/deploy/covis_pl.json --check   exits 1 naming every file that is not what --write would write
  pl_deploy.py DESC --out DIR                         writes both files into DIR instead

Errors in the description exit 2 with a message naming the file and the field.

Description format (JSON, one object)
-------------------------------------
{
  "summary": "one line",                  # goes into the headers of the generated files
  "bitstream": "covis_pl.bit.bin",        # firmware-name the FPGA region loads from /lib/firmware
  "fclk0_mhz": 150,                       # FCLK0: the block design's PCW_FPGA0_PERIPHERAL_FREQMHZ and the
                                          # overlay's assigned-clock-rates
  "udmabuf": {"name": "udmabuf0", "size": "0x01000000"},   # the u-dma-buf node (contiguous DMA memory)
  "slots": [                              # one AXI4-Lite window on M_AXI_GP0 each = one generic-uio node
    {"name": "fast_accel",                # block-design cell = device-tree node = UIO name ([a-z][a-z0-9_]*)
     "compatible": "covis,fast-accel-1",  # what the IP is: "vendor,ip-<register-map major>", the string its
                                          # driver looks for (drivers/device/ip_identity.h); the node's
                                          # compatible is this one followed by "generic-uio"
     "properties": {"covis,max-width": 2048},   # optional: build parameters as one-cell properties, for IPs
                                          # whose register map does not report them (a Vitis export)
     "base": "0x40000000",                # GP0 address, aligned to size
     "size": "0x10000",                   # a power of two, at least 4 KiB
     "control": "s_axi_control",          # the cell's AXI4-Lite slave interface
     "segment": "Reg",                    # its address segment (get_bd_addr_segs <name>/<control>/<segment>)
     "reset": "ap_rst_n",                 # the cell's active-low reset input, tied to the PL reset (EMIO GPIO)
     "irq_f2p": 0,                        # optional: the IRQ_F2P bit its interrupt pin drives (bits 0..n-1 in use)
     "irq_pin": "interrupt",              # with irq_f2p: the cell's interrupt output
     "desc": "..."}                       # what it is (a comment in both files)
  ]
}

Interrupt numbers: IRQ_F2P[7:0] are the GIC's interrupt IDs 61..68 and IRQ_F2P[15:8] are 84..91 (Zynq-7000 TRM,
interrupt map). A device tree names a shared peripheral interrupt by ID - 32 (arm,gic binding: <0 SPI flags>),
so IRQ_F2P[0] is <0 29 4>; 4 = level high.
"""

import argparse
import os
import re
import sys

from desc_json import DescError, load_object, parse_int

NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
# Device-tree compatible strings and property names with a vendor prefix (devicetree specification, 2.3.1).
VENDOR_NAME_RE = re.compile(r"^[a-z][a-z0-9-]*,[a-z0-9][a-z0-9.+_-]*$")
GENERIC_UIO = "generic-uio"
IDENT_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
GP0 = (0x4000_0000, 0x8000_0000)
DTSO = "covis-pl.dtso"
SLOTS_TCL = "covis_pl_slots.tcl"


def interrupt_id(bit):
    return 61 + bit if bit < 8 else 84 + (bit - 8)


def spi(bit):
    return interrupt_id(bit) - 32


def tcl_range(size):
    for unit, shift in (("G", 30), ("M", 20), ("K", 10)):
        if size % (1 << shift) == 0:
            return f"{size >> shift}{unit}"
    return str(size)


class Slot:
    def __init__(self, raw, where):
        known = {"name", "compatible", "properties", "base", "size", "control", "segment", "reset", "irq_f2p",
                 "irq_pin", "desc"}
        for k in raw:
            if k not in known:
                raise DescError(f"{where}: unknown key '{k}' (known: {', '.join(sorted(known))})")
        for k in ("name", "compatible", "base", "size", "control", "segment", "reset"):
            if k not in raw:
                raise DescError(f"{where}: missing key '{k}'")
        self.name = raw["name"]
        if not isinstance(self.name, str) or not NAME_RE.match(self.name):
            raise DescError(f"{where}: name {self.name!r} must match [a-z][a-z0-9_]*")
        where = f"{where} ({self.name})"
        self.base = parse_int(raw["base"], f"{where}.base")
        self.size = parse_int(raw["size"], f"{where}.size")
        if self.size < 4096 or self.size & (self.size - 1):
            raise DescError(f"{where}.size: 0x{self.size:x} must be a power of two of at least 4 KiB")
        if self.base % self.size:
            raise DescError(f"{where}.base: 0x{self.base:08x} is not aligned to its size 0x{self.size:x}")
        if self.base < GP0[0] or self.base + self.size > GP0[1]:
            raise DescError(f"{where}.base: 0x{self.base:08x} + 0x{self.size:x} is outside M_AXI_GP0 "
                            f"(0x{GP0[0]:08x}..0x{GP0[1] - 1:08x})")
        for k in ("control", "segment", "reset"):
            if not isinstance(raw[k], str) or not IDENT_RE.match(raw[k]):
                raise DescError(f"{where}.{k}: {raw[k]!r} is not a block-design pin name")
        self.control = raw["control"]
        self.segment = raw["segment"]
        self.reset = raw["reset"]
        self.compatible = raw["compatible"]
        if not isinstance(self.compatible, str) or not VENDOR_NAME_RE.match(self.compatible):
            raise DescError(f"{where}.compatible: {self.compatible!r} must be \"vendor,ip-name\" (lower case)")
        properties = raw.get("properties", {})
        if not isinstance(properties, dict):
            raise DescError(f"{where}.properties: must be an object of one-cell properties")
        self.properties = {}
        for name, value in properties.items():
            if not VENDOR_NAME_RE.match(name):
                raise DescError(f"{where}.properties: {name!r} must be \"vendor,property-name\" (lower case)")
            number = parse_int(value, f"{where}.properties.{name}")
            if not 0 < number < 1 << 32:
                raise DescError(f"{where}.properties.{name}: {number} must fit one cell (1..0xffffffff)")
            self.properties[name] = number
        self.irq_f2p = raw.get("irq_f2p")
        self.irq_pin = raw.get("irq_pin")
        if (self.irq_f2p is None) != (self.irq_pin is None):
            raise DescError(f"{where}: irq_f2p and irq_pin come together")
        if self.irq_f2p is not None:
            if isinstance(self.irq_f2p, bool) or not isinstance(self.irq_f2p, int) or not 0 <= self.irq_f2p < 16:
                raise DescError(f"{where}.irq_f2p: {self.irq_f2p!r} must be an IRQ_F2P bit 0..15")
            if not isinstance(self.irq_pin, str) or not IDENT_RE.match(self.irq_pin):
                raise DescError(f"{where}.irq_pin: {self.irq_pin!r} is not a block-design pin name")
        self.desc = raw.get("desc", "")
        if not isinstance(self.desc, str) or "*/" in self.desc or "\n" in self.desc:
            raise DescError(f"{where}.desc: must be one line of text without '*/'")


class Desc:
    def __init__(self, path):
        self.path = path
        raw = load_object(path, {"summary", "bitstream", "fclk0_mhz", "udmabuf", "slots"},
                          ("bitstream", "fclk0_mhz", "udmabuf", "slots"))
        self.summary = raw.get("summary", "")
        self.bitstream = raw["bitstream"]
        if not isinstance(self.bitstream, str) or not re.match(r"^[A-Za-z0-9_.-]+$", self.bitstream):
            raise DescError(f"{path}: bitstream {self.bitstream!r} must be a plain file name")
        self.fclk0_mhz = raw["fclk0_mhz"]
        if isinstance(self.fclk0_mhz, bool) or not isinstance(self.fclk0_mhz, int) or not 1 <= self.fclk0_mhz <= 250:
            raise DescError(f"{path}: fclk0_mhz {self.fclk0_mhz!r} must be a whole number of MHz in 1..250")
        udmabuf = raw["udmabuf"]
        if not isinstance(udmabuf, dict) or set(udmabuf) != {"name", "size"}:
            raise DescError(f"{path}: udmabuf must be {{\"name\": ..., \"size\": ...}}")
        if not isinstance(udmabuf["name"], str) or not NAME_RE.match(udmabuf["name"]):
            raise DescError(f"{path}: udmabuf.name {udmabuf['name']!r} must match [a-z][a-z0-9_]*")
        self.udmabuf_name = udmabuf["name"]
        self.udmabuf_size = parse_int(udmabuf["size"], f"{path}: udmabuf.size")
        if self.udmabuf_size <= 0 or self.udmabuf_size % 4096:
            raise DescError(f"{path}: udmabuf.size 0x{self.udmabuf_size:x} must be a positive number of 4 KiB pages")
        if not isinstance(raw["slots"], list) or not raw["slots"]:
            raise DescError(f"{path}: slots must be a non-empty list")
        self.slots = [Slot(s, f"{path}: slots[{i}]") if isinstance(s, dict) else self._not_object(i)
                      for i, s in enumerate(raw["slots"])]
        self._check_together()

    def _not_object(self, i):
        raise DescError(f"{self.path}: slots[{i}] must be an object")

    def _check_together(self):
        names = [s.name for s in self.slots]
        for n in names:
            if names.count(n) > 1:
                raise DescError(f"{self.path}: slot name '{n}' appears twice")
        if self.udmabuf_name in names:
            raise DescError(f"{self.path}: udmabuf.name '{self.udmabuf_name}' is also a slot name")
        ordered = sorted(self.slots, key=lambda s: s.base)
        for a, b in zip(ordered, ordered[1:]):
            if a.base + a.size > b.base:
                raise DescError(f"{self.path}: slots '{a.name}' and '{b.name}' overlap")
        bits = sorted(s.irq_f2p for s in self.slots if s.irq_f2p is not None)
        if len(set(bits)) != len(bits):
            raise DescError(f"{self.path}: two slots drive the same IRQ_F2P bit")
        if bits != list(range(len(bits))):
            raise DescError(f"{self.path}: IRQ_F2P bits {bits} must be 0..n-1 (one concat input each)")

    def irq_slots(self):
        return sorted((s for s in self.slots if s.irq_f2p is not None), key=lambda s: s.irq_f2p)


def regenerate_hint(desc_path):
    return f"python3 hw/util/pl_deploy.py {desc_path} --write"


def gen_dtso(d, desc_path):
    o = []
    w = o.append
    w(f"// Generated by hw/util/pl_deploy.py from {desc_path}; edit that and run")
    w(f"//   {regenerate_hint(desc_path)}")
    w("// (ctest deploy_files_rendered fails while this file differs from what the description renders).")
    w("//")
    w(f"// Device-tree overlay of the {d.summary}.")
    w("// Needs a kernel with the Zynq FPGA manager, the base tree's fpga_full region (zynq-7000.dtsi), configfs")
    w("// overlays, uio_pdrv_genirq loaded with of_id=generic-uio, u-dma-buf, and the xlnx,fclk driver of the vendor")
    w("// kernel. scripts/deploy applies it:")
    w("//   mkdir /sys/kernel/config/device-tree/overlays/covis")
    w("//   cat /lib/firmware/covis-pl.dtbo > /sys/kernel/config/device-tree/overlays/covis/dtbo")
    w(f"// which programs /lib/firmware/{d.bitstream} through the region and only then adds the nodes below;")
    w("// rmdir of that folder removes them (and must come before the overlay is applied again).")
    w("//")
    w("// Interrupts: IRQ_F2P[n] is interrupt ID 61 + n (n < 8) or 84 + n - 8, written as <0 ID-32 4> (SPI, level high).")
    w("// Identity: a slot's compatible names its IP and register-map major, then generic-uio (what uio_pdrv_genirq")
    w("// binds to); the drivers identify an IP by it (drivers/device/ip_identity.h), which an IP without ID registers")
    w("// (a Vitis export) needs, and read the build parameters such an IP does not report from its covis,* cells.")
    w("/dts-v1/;")
    w("/plugin/;")
    w("")
    w("/ {")
    w("\tfragment@0 {")
    w("\t\ttarget = <&fpga_full>;")
    w("\t\t__overlay__ {")
    w(f"\t\t\tfirmware-name = \"{d.bitstream}\";")
    w("\t\t};")
    w("\t};")
    w("")
    w("\tfragment@1 {")
    w("\t\ttarget = <&amba>;")
    w("\t\t__overlay__ {")
    w("\t\t\t#address-cells = <1>;")
    w("\t\t\t#size-cells = <1>;")
    w("")
    w("\t\t\t/*")
    w("\t\t\t * FCLK0 (clkc output 15) clocks the whole PL. The FPGA manager programs the fabric but leaves the PS")
    w("\t\t\t * clocks as they are, and the kernel gates an FCLK that no driver holds at boot (unless booted with")
    w("\t\t\t * clk_ignore_unused), so the first GP0 access would hang the CPU. The fpga-region binding gives a")
    w("\t\t\t * region no clock properties and of-fpga-region applies none: this node's driver enables the clock,")
    w("\t\t\t * and the platform bus applies assigned-clock-rates before that driver probes.")
    w("\t\t\t */")
    w("\t\t\tfclk0: fclk0 {")
    w("\t\t\t\tcompatible = \"xlnx,fclk\";")
    w("\t\t\t\tclocks = <&clkc 15>;")
    w("\t\t\t\tassigned-clocks = <&clkc 15>;")
    w(f"\t\t\t\tassigned-clock-rates = <{d.fclk0_mhz * 1000000}>;")
    w("\t\t\t};")
    for s in d.slots:
        w("")
        w(f"\t\t\t/* {s.desc} */" if s.desc else "\t\t\t/* slot */")
        w(f"\t\t\t{s.name}: {s.name}@{s.base:08x} {{")
        w(f"\t\t\t\tcompatible = \"{s.compatible}\", \"{GENERIC_UIO}\";")
        w(f"\t\t\t\treg = <0x{s.base:08x} 0x{s.size:x}>;")
        for name, value in s.properties.items():
            w(f"\t\t\t\t{name} = <{value}>;")
        if s.irq_f2p is not None:
            w("\t\t\t\tinterrupt-parent = <&intc>;")
            w(f"\t\t\t\tinterrupts = <0 {spi(s.irq_f2p)} 4>;\t/* IRQ_F2P[{s.irq_f2p}] = interrupt ID "
              f"{interrupt_id(s.irq_f2p)} */")
        w("\t\t\t};")
    w("")
    w(f"\t\t\t/* {d.udmabuf_size >> 20} MiB of physically contiguous DMA memory: /dev/{d.udmabuf_name} + "
      f"/sys/class/u-dma-buf/{d.udmabuf_name} */")
    w(f"\t\t\t{d.udmabuf_name}: {d.udmabuf_name} {{")
    w("\t\t\t\tcompatible = \"ikwzm,u-dma-buf\";")
    w(f"\t\t\t\tdevice-name = \"{d.udmabuf_name}\";")
    w(f"\t\t\t\tsize = <0x{d.udmabuf_size:08x}>;")
    w("\t\t\t};")
    w("\t\t};")
    w("\t};")
    w("};")
    return "\n".join(o) + "\n"


def gen_slots_tcl(d, desc_path):
    o = []
    w = o.append
    clk = f'/ps7/FCLK_CLK0 ({d.fclk0_mhz} MHz)'
    w(f"# Generated by hw/util/pl_deploy.py from {desc_path}; edit that and run")
    w(f"#   {regenerate_hint(desc_path)}")
    w("# (ctest deploy_files_rendered fails while this file differs from what the description renders).")
    w("# Sourced by covis_bd.tcl, which sets FCLK0 from covis_fclk0_mhz and, once the cells exist, calls")
    w("# covis_slot_control (every slot's control port on M_AXI_GP0), covis_slot_interrupts (IRQ_F2P),")
    w("# covis_slot_resets (every slot's reset input on the PL reset) and covis_slot_addresses (the fixed GP0")
    w("# addresses the overlay lists).")
    w("")
    w(f"set covis_fclk0_mhz {d.fclk0_mhz}")
    w("")
    w("proc covis_slot_control {} {")
    for s in d.slots:
        w(f"  apply_bd_automation -rule xilinx.com:bd_rule:axi4 -config {{Master \"/ps7/M_AXI_GP0\" Clk \"{clk}\"}} "
          f"[get_bd_intf_pins {s.name}/{s.control}]")
    w("}")
    w("")
    irqs = d.irq_slots()
    w("proc covis_slot_interrupts {} {")
    w("  set irq [create_bd_cell -type ip -vlnv xilinx.com:ip:xlconcat irq_concat]")
    w(f"  set_property CONFIG.NUM_PORTS {{{len(irqs)}}} $irq")
    for s in irqs:
        w(f"  connect_bd_net [get_bd_pins {s.name}/{s.irq_pin}] [get_bd_pins irq_concat/In{s.irq_f2p}]"
          f"  ;# IRQ_F2P[{s.irq_f2p}]: {s.desc}" if s.desc else
          f"  connect_bd_net [get_bd_pins {s.name}/{s.irq_pin}] [get_bd_pins irq_concat/In{s.irq_f2p}]")
    w("  connect_bd_net [get_bd_pins irq_concat/dout] [get_bd_pins ps7/IRQ_F2P]")
    w("}")
    w("")
    w("# A slot's reset input on peripheral_aresetn of the reset block that the EMIO GPIO drives. The AXI automation")
    w("# ties only the resets it associates with the control port's clock; a reset already on that net stays, one on")
    w("# another net stops the script.")
    w("proc covis_reset_pin {pl_reset pin} {")
    w("  set want [get_bd_nets -of_objects [get_bd_pins $pl_reset/peripheral_aresetn]]")
    w("  set have [get_bd_nets -quiet -of_objects [get_bd_pins $pin]]")
    w("  if {$have eq \"\"} {")
    w("    connect_bd_net [get_bd_pins $pl_reset/peripheral_aresetn] [get_bd_pins $pin]")
    w("  } elseif {$have ne $want} {")
    w("    puts \"covis_pl_slots.tcl: $pin is on $have, not on the PL reset $want\"")
    w("    exit 1")
    w("  }")
    w("}")
    w("")
    w("proc covis_slot_resets {pl_reset} {")
    for s in d.slots:
        w(f"  covis_reset_pin $pl_reset {s.name}/{s.reset}")
    w("}")
    w("")
    w("proc covis_slot_addresses {} {")
    for s in d.slots:
        w(f"  assign_bd_address -offset 0x{s.base:08x} -range {tcl_range(s.size)} "
          f"[get_bd_addr_segs {s.name}/{s.control}/{s.segment}]")
    w("}")
    return "\n".join(o) + "\n"


def rendered(d, desc_path):
    return {DTSO: gen_dtso(d, desc_path), SLOTS_TCL: gen_slots_tcl(d, desc_path)}


def display_path(path):
    """The description's path as the headers name it: relative to the repository, never a machine path."""
    here = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    rel = os.path.relpath(os.path.abspath(path), here)
    return rel if not rel.startswith("..") else os.path.basename(path)


def main(argv):
    ap = argparse.ArgumentParser(description="Render the PL's device-tree overlay and block-design slot Tcl "
                                             "from one JSON description (format: see this file's header).")
    ap.add_argument("desc", help="hw/top/deploy/covis_pl.json")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="rewrite the files beside the description")
    mode.add_argument("--check", action="store_true", help="fail if a file beside the description is stale")
    mode.add_argument("--out", metavar="DIR", help="write the files into DIR")
    args = ap.parse_args(argv)
    try:
        d = Desc(args.desc)
        files = rendered(d, display_path(args.desc))
    except DescError as e:
        print(f"pl_deploy: {e}", file=sys.stderr)
        return 2
    folder = args.out if args.out else os.path.dirname(os.path.abspath(args.desc))
    stale = []
    for name, text in files.items():
        path = os.path.join(folder, name)
        try:
            with open(path, encoding="utf-8") as f:
                old = f.read()
        except OSError:
            old = None
        if old == text:
            continue
        if args.check:
            stale.append(path)
        else:
            os.makedirs(folder, exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
    if stale:
        for path in stale:
            print(f"pl_deploy: {path} is not what {args.desc} renders; run: {regenerate_hint(display_path(args.desc))}",
                  file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
