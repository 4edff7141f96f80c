#include "tests/unit/orb_driver/hls_orb_kernels.h"

#include "sim/orb/orb_csim.h"
#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"

namespace covis::test {

namespace lregs = covis::regs::orb_level;
namespace pregs = covis::regs::orb_patch;

namespace {

uint32_t Arg(const std::map<uint32_t, uint32_t>& args, uint32_t offset) {
  auto it = args.find(offset);
  return it == args.end() ? 0 : it->second;
}

sim::OrbBusMemory Memory(FakeDdr& ddr) { return sim::OrbBusMemory{ddr.bytes.data(), ddr.bytes.size(), ddr.base}; }

}  // namespace

FakeOrbKernels HlsOrbKernels() {
  FakeOrbKernels k;
  k.level = [](const std::map<uint32_t, uint32_t>& a, FakeDdr& ddr) {
    sim::OrbLevelRegs r;
    r.src_addr = Arg(a, lregs::kSrcAddr);
    r.src_stride = Arg(a, lregs::kSrcStride);
    r.width = Arg(a, lregs::kWidth);
    r.height = Arg(a, lregs::kHeight);
    r.threshold = Arg(a, lregs::kThreshold);
    r.edge = Arg(a, lregs::kEdge);
    r.corner_addr = Arg(a, lregs::kCornerAddr);
    r.corner_capacity = Arg(a, lregs::kCornerCapacity);
    r.blur_addr = Arg(a, lregs::kBlurAddr);
    r.blur_stride = Arg(a, lregs::kBlurStride);
    r.next_addr = Arg(a, lregs::kNextAddr);
    r.next_stride = Arg(a, lregs::kNextStride);
    r.next_width = Arg(a, lregs::kNextWidth);
    r.next_height = Arg(a, lregs::kNextHeight);
    r.coef_addr = Arg(a, lregs::kCoefAddr);
    const sim::OrbLevelOutRegs out = sim::RunOrbLevelCsim(Memory(ddr), r);
    return std::map<uint32_t, uint32_t>{
        {lregs::kCornerCount, out.corner_count}, {lregs::kStatus, out.status}, {lregs::kCycles, out.cycles}};
  };
  k.patch = [](const std::map<uint32_t, uint32_t>& a, FakeDdr& ddr) {
    sim::OrbPatchRegs r;
    r.mode = Arg(a, pregs::kMode);
    r.level_addr = Arg(a, pregs::kLevelAddr);
    r.level_stride = Arg(a, pregs::kLevelStride);
    r.blur_addr = Arg(a, pregs::kBlurAddr);
    r.blur_stride = Arg(a, pregs::kBlurStride);
    r.width = Arg(a, pregs::kWidth);
    r.height = Arg(a, pregs::kHeight);
    r.kp_addr = Arg(a, pregs::kKpAddr);
    r.kp_count = Arg(a, pregs::kKpCount);
    r.out_addr = Arg(a, pregs::kOutAddr);
    const sim::OrbPatchOutRegs out = sim::RunOrbPatchCsim(Memory(ddr), r);
    return std::map<uint32_t, uint32_t>{{pregs::kStatus, out.status}, {pregs::kCycles, out.cycles}};
  };
  return k;
}

}  // namespace covis::test
