// The board's deployment artefacts checked against each other without a board: the device-tree overlay
// (hw/top/deploy/covis-pl.dtso), the Vivado block design (hw/top/deploy/*.tcl) and scripts/deploy --dry-run.
// The overlay and the Tcl are parsed independently of the renderer that writes them (hw/util/pl_deploy.py), so a
// wrong rule in the renderer shows up here and not only as a stale file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "drivers/device/axi_dma.h"
#include "drivers/gpio/gpio.h"

namespace covis::drivers {
namespace {

namespace fs = std::filesystem;

fs::path SourceDir() {
  if (const char* dir = std::getenv("COVIS_SOURCE_DIR")) return dir;
  return COVIS_TEST_SOURCE_DIR;
}

fs::path DeployDir() { return SourceDir() / "hw" / "top" / "deploy"; }

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// ---- A small device-tree source reader: nodes, labels dropped, properties as their cells or strings. ----

struct DtNode {
  std::string name;                                       // "fast_accel@40000000"
  std::map<std::string, std::vector<std::string>> props;  // cells ("0", "&clkc", "0x40000000") or strings
  std::vector<DtNode> children;

  bool Has(const std::string& prop) const { return props.count(prop) != 0; }
  const std::vector<std::string>& Prop(const std::string& prop) const {
    static const std::vector<std::string> none;
    const auto it = props.find(prop);
    return it == props.end() ? none : it->second;
  }
};

std::vector<std::string> DtsTokens(const std::string& text) {
  std::vector<std::string> tokens;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i);
      if (i == std::string::npos) break;
      i += 2;
    } else if (c == '"') {
      const size_t end = text.find('"', i + 1);
      tokens.push_back("\"" + text.substr(i + 1, end - i - 1));  // a leading quote marks a string
      i = end + 1;
    } else if (std::string("{};=,<>:").find(c) != std::string::npos) {
      tokens.emplace_back(1, c);
      ++i;
    } else {
      const size_t start = i;
      // A comma inside a word belongs to it ("covis,max-width"); between values it is a token of its own.
      while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) &&
             std::string("{};=<>:\"").find(text[i]) == std::string::npos) {
        ++i;
      }
      tokens.push_back(text.substr(start, i - start));
    }
  }
  return tokens;
}

class DtsReader {
 public:
  explicit DtsReader(const std::string& text) : tokens_(DtsTokens(text)) {}

  DtNode Root() {
    DtNode root;
    root.name = "/";
    while (pos_ < tokens_.size()) {
      const std::string word = Take();
      if (word == "/" && Peek() == "{") {
        Take();
        Body(root);
        Expect(";");
      } else {
        Expect(";");  // /dts-v1/; /plugin/;
      }
    }
    return root;
  }

 private:
  void Body(DtNode& node) {
    while (Peek() != "}") {
      std::string word = Take();
      if (Peek() == ":") {  // a label
        Take();
        word = Take();
      }
      if (Peek() == "{") {
        Take();
        DtNode child;
        child.name = word;
        Body(child);
        Expect(";");
        node.children.push_back(std::move(child));
      } else if (Peek() == "=") {
        Take();
        std::vector<std::string>& values = node.props[word];
        while (Peek() != ";") {
          const std::string t = Take();
          if (t == "<") {
            while (Peek() != ">") values.push_back(Take());
            Take();
          } else if (t != ",") {
            values.push_back(t.substr(1));
          }
        }
        Take();
      } else {
        Expect(";");
        node.props[word];
      }
    }
    Take();
  }
  std::string Peek() const { return pos_ < tokens_.size() ? tokens_[pos_] : ""; }
  std::string Take() {
    if (pos_ >= tokens_.size()) throw std::runtime_error("device-tree source ends early");
    return tokens_[pos_++];
  }
  void Expect(const std::string& t) {
    const std::string got = Take();
    if (got != t) throw std::runtime_error("device-tree source: expected '" + t + "', got '" + got + "'");
  }

  std::vector<std::string> tokens_;
  size_t pos_ = 0;
};

void Collect(const DtNode& node, std::vector<const DtNode*>& out) {
  out.push_back(&node);
  for (const auto& child : node.children) Collect(child, out);
}

std::vector<const DtNode*> AllNodes(const DtNode& root) {
  std::vector<const DtNode*> nodes;
  Collect(root, nodes);
  return nodes;
}

DtNode Overlay() { return DtsReader(ReadText(DeployDir() / "covis-pl.dtso")).Root(); }

// A register window for uio_pdrv_genirq: its compatible ends with generic-uio (of_id=generic-uio).
bool IsUioNode(const DtNode& node) {
  const auto& compatible = node.Prop("compatible");
  return !compatible.empty() && compatible.back() == "generic-uio";
}

// "fast_accel@40000000" -> "fast_accel".
std::string NodeName(const DtNode& node) { return node.name.substr(0, node.name.find('@')); }

uint64_t Number(const std::string& text) { return std::stoull(text, nullptr, 0); }

// ---- The block design: every Tcl file of hw/top/deploy, comments dropped, continued lines joined. ----

std::string BlockDesign() {
  std::string all;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(DeployDir())) {
    if (e.path().extension() == ".tcl") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::istringstream in(ReadText(f));
    std::string line, joined;
    while (std::getline(in, line)) {
      const size_t first = line.find_first_not_of(" \t");
      if (first != std::string::npos && line[first] == '#') continue;
      if (!line.empty() && line.back() == '\\') {
        joined += line.substr(0, line.size() - 1) + " ";
        continue;
      }
      all += joined + line + "\n";
      joined.clear();
    }
  }
  return all;
}

// Zynq-7000 TRM, interrupt map: IRQ_F2P[7:0] are interrupt IDs 61..68, IRQ_F2P[15:8] are 84..91.
int InterruptIdOfIrqF2p(int bit) { return bit < 8 ? 61 + bit : 84 + (bit - 8); }

struct BdSlot {
  uint64_t base = 0;
  uint64_t range = 0;
  int irq_f2p = -1;
};

uint64_t Range(const std::string& text) {
  const uint64_t n = std::stoull(text);
  switch (text.back()) {
    case 'K': return n << 10;
    case 'M': return n << 20;
    case 'G': return n << 30;
    default: return n;
  }
}

// Cell name -> address window and IRQ_F2P bit, from assign_bd_address and the xlconcat feeding IRQ_F2P.
std::map<std::string, BdSlot> BlockDesignSlots(const std::string& tcl) {
  std::map<std::string, BdSlot> slots;
  const std::regex address(R"(assign_bd_address\s+-offset\s+(0x[0-9A-Fa-f]+)\s+-range\s+(\w+)\s+\[get_bd_addr_segs\s+([\w]+)/)");
  for (std::sregex_iterator it(tcl.begin(), tcl.end(), address), end; it != end; ++it) {
    slots[(*it)[3]].base = Number((*it)[1]);
    slots[(*it)[3]].range = Range((*it)[2]);
  }
  const std::regex irq(R"(connect_bd_net\s+\[get_bd_pins\s+(\w+)/\w+\]\s+\[get_bd_pins\s+irq_concat/In(\d+)\])");
  for (std::sregex_iterator it(tcl.begin(), tcl.end(), irq), end; it != end; ++it) {
    slots[(*it)[1]].irq_f2p = std::stoi((*it)[2]);
  }
  return slots;
}

// `set name value` of the Tcl, for properties given through a variable.
std::string TclValue(const std::string& tcl, const std::string& text) {
  if (text.empty() || text[0] != '$') return text;
  std::smatch m;
  const std::regex set("\\bset\\s+" + text.substr(1) + "\\s+(\\S+)");
  return std::regex_search(tcl, m, set) ? m[1].str() : "";
}

TEST(BoardDeploy, OverlayInterruptsAreTheIrqF2pLinesOfTheBlockDesign) {
  const std::string tcl = BlockDesign();
  ASSERT_TRUE(std::regex_search(tcl, std::regex(R"(connect_bd_net\s+\[get_bd_pins\s+irq_concat/dout\]\s+\[get_bd_pins\s+ps7/IRQ_F2P\])")))
      << "the interrupt concat does not feed IRQ_F2P";
  const auto slots = BlockDesignSlots(tcl);
  std::map<uint64_t, std::string> cell_at;
  int wired = 0;
  for (const auto& [cell, slot] : slots) {
    ASSERT_NE(slot.range, 0u) << cell << " has an interrupt but no address in the block design";
    cell_at[slot.base] = cell;
    wired += slot.irq_f2p >= 0;
  }
  ASSERT_GE(wired, 4);

  int checked = 0;
  size_t windows = 0;
  const DtNode overlay = Overlay();
  for (const DtNode* node : AllNodes(overlay)) {
    if (!IsUioNode(*node)) continue;
    ++windows;
    const auto& reg = node->Prop("reg");
    ASSERT_EQ(reg.size(), 2u) << node->name;
    const uint64_t base = Number(reg[0]);
    ASSERT_EQ(cell_at.count(base), 1u) << node->name << " at " << reg[0] << " is not a window of the block design";
    const BdSlot& slot = slots.at(cell_at[base]);
    EXPECT_EQ(Number(reg[1]), slot.range) << node->name;
    if (slot.irq_f2p < 0) {
      EXPECT_FALSE(node->Has("interrupts")) << node->name << " claims an interrupt the block design does not wire";
      continue;
    }
    const auto& irq = node->Prop("interrupts");
    ASSERT_EQ(irq.size(), 3u) << node->name << " needs interrupts = <0 SPI 4> for IRQ_F2P[" << slot.irq_f2p << "]";
    EXPECT_EQ(node->Prop("interrupt-parent"), std::vector<std::string>{"&intc"}) << node->name;
    EXPECT_EQ(irq[0], "0") << node->name << ": PL interrupts are shared peripheral interrupts";
    // GIC binding: the second cell of an SPI is its interrupt ID minus 32.
    EXPECT_EQ(Number(irq[1]) + 32, static_cast<uint64_t>(InterruptIdOfIrqF2p(slot.irq_f2p)))
        << node->name << " is wired to IRQ_F2P[" << slot.irq_f2p << "] = interrupt ID "
        << InterruptIdOfIrqF2p(slot.irq_f2p) << ", i.e. SPI " << InterruptIdOfIrqF2p(slot.irq_f2p) - 32
        << ", but the overlay says <" << irq[0] << " " << irq[1] << " " << irq[2] << ">";
    EXPECT_EQ(irq[2], "4") << node->name << ": level high";
    ++checked;
  }
  EXPECT_EQ(windows, slots.size()) << "every address window of the block design is a UIO node of the overlay";
  EXPECT_EQ(checked, wired) << "every IRQ_F2P line of the block design has its node in the overlay";
}

TEST(BoardDeploy, OverlayProgramsTheRegionAndEnablesFclk0AtTheBlockDesignsRate) {
  const std::string tcl = BlockDesign();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(tcl, m, std::regex(R"(CONFIG\.PCW_FPGA0_PERIPHERAL_FREQMHZ\s+\{?(\$?\w+)\}?)")));
  const std::string mhz = TclValue(tcl, m[1]);
  ASSERT_FALSE(mhz.empty()) << m[1];

  const DtNode root = Overlay();
  // The bitstream goes through the base tree's FPGA region, so the nodes appear only once the PL is programmed.
  const DtNode* region = nullptr;
  for (const auto& fragment : root.children) {
    if (fragment.Prop("target") == std::vector<std::string>{"&fpga_full"}) {
      for (const auto& o : fragment.children) {
        if (o.name == "__overlay__") region = &o;
      }
    }
  }
  ASSERT_NE(region, nullptr) << "no fragment targets the FPGA region &fpga_full";
  ASSERT_EQ(region->Prop("firmware-name").size(), 1u);
  EXPECT_EQ(region->Prop("firmware-name")[0], "covis_pl.bit.bin");

  // FCLK0 is clkc output 15 (bindings/clock/zynq-7000.txt). The fpga-region binding gives a region no clock
  // properties and of-fpga-region applies none, so the claim sits on a node whose driver enables the clock
  // (xlnx,fclk) and whose assigned-clock-rates the platform bus applies before that driver probes.
  const DtNode* fclk = nullptr;
  for (const DtNode* node : AllNodes(root)) {
    if (node->Prop("compatible") == std::vector<std::string>{"xlnx,fclk"}) fclk = node;
  }
  ASSERT_NE(fclk, nullptr) << "nothing in the overlay enables FCLK0: the first GP0 access to an unclocked PL hangs";
  const std::vector<std::string> fclk0{"&clkc", "15"};
  EXPECT_EQ(fclk->Prop("clocks"), fclk0);
  EXPECT_EQ(fclk->Prop("assigned-clocks"), fclk0);
  ASSERT_EQ(fclk->Prop("assigned-clock-rates").size(), 1u);
  EXPECT_EQ(Number(fclk->Prop("assigned-clock-rates")[0]), std::stoull(mhz) * 1000000);
}

TEST(BoardDeploy, EmioGpioDrivesThePlResetActiveHigh) {
  const std::string tcl = BlockDesign();
  EXPECT_TRUE(std::regex_search(tcl, std::regex(R"(PCW_GPIO_EMIO_GPIO_ENABLE\s+\{1\})")));
  EXPECT_TRUE(std::regex_search(tcl, std::regex(R"(connect_bd_net\s+\[get_bd_pins\s+ps7/GPIO_O\]\s+\[get_bd_pins\s+\$?\w+/aux_reset_in\])")))
      << "the EMIO GPIO is enabled but drives nothing";
  // The EMIO output reads 0 from PS reset until Linux requests the line, so only an active-high reset lets the PL
  // run before (or without) --reset-gpio; the reset line's default polarity must say the same.
  EXPECT_TRUE(std::regex_search(tcl, std::regex(R"(C_AUX_RESET_HIGH\s+\{1\})")));
  EXPECT_FALSE(gpio::ResetLineOptions{}.active_low);
}

// ---- The register descriptions (hw/ip/<ip>/data/<ip>.regs.json), read for what the overlay must say. ----

struct RegsDescription {
  uint32_t version_major = 0;
  std::map<std::string, uint32_t> params;  // "MAX_WIDTH" -> its default
};

RegsDescription ReadRegs(const std::string& ip) {
  const std::string text = ReadText(SourceDir() / "hw" / "ip" / ip / "data" / (ip + ".regs.json"));
  RegsDescription d;
  std::smatch m;
  if (std::regex_search(text, m, std::regex(R"re("version"\s*:\s*"(0x[0-9A-Fa-f]+)")re"))) {
    d.version_major = static_cast<uint32_t>(Number(m[1]) >> 16);
  }
  const std::regex param(R"re(\{\s*"name"\s*:\s*"(\w+)"\s*,\s*"default"\s*:\s*(\d+))re");
  const size_t params = text.find("\"params\"");
  const size_t end = text.find(']', params);
  if (params != std::string::npos && end != std::string::npos) {
    const std::string list = text.substr(params, end - params);
    for (std::sregex_iterator it(list.begin(), list.end(), param), stop; it != stop; ++it) {
      d.params[(*it)[1]] = static_cast<uint32_t>(std::stoul((*it)[2]));
    }
  }
  return d;
}

// "MAX_WIDTH" -> "covis,max-width": the one-cell property a driver reads when the register map lacks the word.
std::string ParamProperty(std::string param) {
  for (char& c : param) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return "covis," + param;
}

// Every UIO node names its IP the way its driver identifies it (drivers/device/ip_identity.h): an IP with a
// register description as "covis,<ip>-accel-<register-map major>" with its build parameters as covis,* cells
// (what a Vitis export, which has no ID or parameter registers, is known by), a DMA as the simple-mode AXI DMA,
// the framer as itself.
TEST(BoardDeploy, OverlayNamesEveryIpAsItsDriverIdentifiesIt) {
  const DtNode overlay = Overlay();
  int ips = 0, nodes = 0;
  for (const DtNode* node : AllNodes(overlay)) {
    if (!IsUioNode(*node)) continue;
    ++nodes;
    const std::string name = NodeName(*node);
    const auto& compatible = node->Prop("compatible");
    ASSERT_EQ(compatible.size(), 2u) << name << ": the IP's compatible, then generic-uio";
    const size_t accel = name.rfind("_accel");
    if (accel != std::string::npos && accel + 6 == name.size()) {
      const std::string ip = name.substr(0, accel);
      const RegsDescription regs = ReadRegs(ip);
      ASSERT_NE(regs.version_major, 0u) << ip << ".regs.json has no version";
      EXPECT_EQ(compatible[0], "covis," + ip + "-accel-" + std::to_string(regs.version_major)) << name;
      ASSERT_FALSE(regs.params.empty()) << ip;
      for (const auto& [param, value] : regs.params) {
        ASSERT_EQ(node->Prop(ParamProperty(param)).size(), 1u) << name << " needs " << ParamProperty(param);
        EXPECT_EQ(Number(node->Prop(ParamProperty(param))[0]), value) << name << " " << ParamProperty(param);
      }
      ++ips;
    } else if (name.size() > 4 && name.compare(name.size() - 4, 4, "_dma") == 0) {
      EXPECT_EQ(compatible[0], kAxiDmaCompatible) << name;
    } else if (name.size() > 7 && name.compare(name.size() - 7, 7, "_framer") == 0) {
      EXPECT_EQ(compatible[0], "covis,axis-video-framer-1") << name;  // drivers/fast: kVideoFramerCompatible
    } else {
      ADD_FAILURE() << name << ": a UIO node no driver identifies";
    }
  }
  EXPECT_EQ(ips, 2) << "fast_accel and match_accel";
  EXPECT_EQ(nodes, 5);
}

// The HLS IPs have no reset register (ap_ctrl_hs: an IP stuck inside a frame waits for its stream forever) and
// the framer has none either: only the PL reset brings them back. Every slot's reset input hangs on the
// peripheral reset of the block whose auxiliary reset the EMIO GPIO drives.
TEST(BoardDeploy, EveryIpIsResetByTheEmioResetLine) {
  const std::string tcl = BlockDesign();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(tcl, m, std::regex(R"(connect_bd_net\s+\[get_bd_pins\s+ps7/GPIO_O\]\s+\[get_bd_pins\s+\$(\w+)/aux_reset_in\])")));
  const std::string block = m[1];
  EXPECT_TRUE(std::regex_search(tcl, std::regex("\\bcovis_slot_resets\\s+\\$" + block + "\\b")))
      << "the slots' resets are not tied to the block the EMIO GPIO drives ($" << block << ")";
  // covis_reset_pin ties the pin to <block>/peripheral_aresetn.
  EXPECT_TRUE(std::regex_search(tcl, std::regex(R"(connect_bd_net\s+\[get_bd_pins\s+\$pl_reset/peripheral_aresetn\]\s+\[get_bd_pins\s+\$pin\])")));
  std::map<std::string, std::string> reset_of;
  const std::regex tie(R"(covis_reset_pin\s+\$pl_reset\s+(\w+)/(\w+))");
  for (std::sregex_iterator it(tcl.begin(), tcl.end(), tie), end; it != end; ++it) reset_of[(*it)[1]] = (*it)[2];
  const auto slots = BlockDesignSlots(tcl);
  ASSERT_EQ(slots.size(), 5u);
  for (const auto& [cell, slot] : slots) {
    ASSERT_EQ(reset_of.count(cell), 1u) << cell << "'s reset is not on the PL reset";
    const std::string& pin = reset_of[cell];
    if (cell.find("_accel") != std::string::npos) {
      EXPECT_EQ(pin, "ap_rst_n") << cell << ": the reset of a Vitis HLS export";
    } else if (cell.find("_dma") != std::string::npos) {
      EXPECT_EQ(pin, "axi_resetn") << cell << ": the AXI DMA's reset";
    } else {
      EXPECT_EQ(pin, "rst_ni") << cell << ": hw/top/rtl/axis_video_framer.sv's reset";
    }
  }
}

std::string DeployDryRun() {
  const std::string command = "'" + (SourceDir() / "scripts" / "deploy").string() + "' --board root@zynq.example --dry-run 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr);
  if (pipe == nullptr) return "";
  std::string out;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  EXPECT_EQ(::pclose(pipe), 0) << out;
  return out;
}

// The position of the first line of `out` that matches `pattern`, or npos.
size_t LineMatching(const std::string& out, const std::string& pattern) {
  const std::regex re(pattern);
  std::istringstream in(out);
  std::string line;
  size_t at = 0;
  while (std::getline(in, line)) {
    if (std::regex_search(line, re)) return at;
    at += line.size() + 1;
  }
  return std::string::npos;
}

TEST(BoardDeploy, DeployCrossBuildsWithTheArmhfToolchainAndBundlesTheBinary) {
  const std::string out = DeployDryRun();
  const size_t cross = LineMatching(out, R"(^\+ env COVIS_BUILD_DIR=\S+ \S*scripts/cross armhf$)");
  const size_t bundle = LineMatching(out, R"(^\+ python3 \S*scripts/bundle\.py --binary \S*/sw/cli/covis .*--overlay \S*covis-pl\.dtso .*--pl-load \S*covis-pl-load .*--bitstream \S*covis_pl\.bit\.bin)");
  ASSERT_NE(cross, std::string::npos) << out;
  ASSERT_NE(bundle, std::string::npos) << out;
  EXPECT_LT(cross, bundle);
  // pkg-config reads PKG_CONFIG_LIBDIR from its environment only; as a CMake -D it is ignored and the host's .pc
  // files (x86-64 -L paths) end up in the armhf link. The toolchain file sets the environment.
  const std::string toolchain = ReadText(SourceDir() / "cmake" / "toolchains" / "armhf.cmake");
  EXPECT_NE(toolchain.find("set(ENV{PKG_CONFIG_LIBDIR} \"${COVIS_ARMHF_SYSROOT}/usr/lib/arm-linux-gnueabihf/pkgconfig"),
            std::string::npos);
  EXPECT_EQ(toolchain.find("-DPKG_CONFIG_LIBDIR"), std::string::npos);
}

TEST(BoardDeploy, DeployInstallsTheBundleThenAppliesTheOverlay) {
  const std::string out = DeployDryRun();
  const size_t copy = LineMatching(out, R"(^\+ scp -rq \S*bundle/\. root@zynq\.example:/opt/covis\.new/$)");
  const size_t install = LineMatching(out, R"(^\+ ssh root@zynq\.example sh /opt/covis\.new/install\.sh /)");
  const size_t load = LineMatching(out, R"(^\+ ssh root@zynq\.example /opt/covis/covis-pl-load$)");
  const size_t check = LineMatching(out, "covis info --accel board");
  ASSERT_NE(copy, std::string::npos) << out;
  ASSERT_NE(install, std::string::npos) << out;
  ASSERT_NE(load, std::string::npos) << out;
  ASSERT_NE(check, std::string::npos) << out;
  EXPECT_LT(copy, install);
  EXPECT_LT(install, load);
  EXPECT_LT(load, check);
}

TEST(BoardDeploy, PlLoadReappliesTheOverlayWithItsDriversLoaded) {
  const std::string script = ReadText(SourceDir() / "hw" / "top" / "deploy" / "covis-pl-load");
  const std::string overlay = "/sys/kernel/config/device-tree/overlays/covis";
  const size_t remove = LineMatching(script, R"(rmdir "\$overlay")");
  const size_t uio = LineMatching(script, R"(^modprobe uio_pdrv_genirq of_id=generic-uio)");
  const size_t udmabuf = LineMatching(script, R"(^modprobe u-dma-buf)");
  const size_t apply = LineMatching(script, R"(^mkdir "\$overlay")");
  const size_t dtbo = LineMatching(script, R"(cat /lib/firmware/covis-pl\.dtbo > "\$overlay/dtbo")");
  ASSERT_NE(script.find("overlay=" + overlay), std::string::npos) << script;
  ASSERT_NE(remove, std::string::npos) << "an overlay already applied must be removed first\n" << script;
  ASSERT_NE(uio, std::string::npos) << script;
  ASSERT_NE(udmabuf, std::string::npos) << script;
  ASSERT_NE(apply, std::string::npos) << script;
  ASSERT_NE(dtbo, std::string::npos) << script;
  EXPECT_LT(remove, apply);
  EXPECT_LT(uio, apply);
  EXPECT_LT(udmabuf, apply);
  EXPECT_LT(apply, dtbo);
  // The region loads the bitstream under the name the overlay asks for, whatever --bitstream was called: the
  // bundle stores it as firmware/covis_pl.bit.bin and install.sh copies that name into /lib/firmware.
  const std::string bundle = ReadText(SourceDir() / "scripts" / "bundle.py");
  EXPECT_NE(bundle.find(R"(os.path.join(staging, "firmware", "covis_pl.bit.bin"))"), std::string::npos);
  EXPECT_NE(bundle.find(R"(cp "$here/firmware/covis_pl.bit.bin" "$root/lib/firmware/")"), std::string::npos);
}

}  // namespace
}  // namespace covis::drivers
