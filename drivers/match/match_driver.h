#pragma once
// Driver of the matcher accelerator (hw/ip/match match_accel behind a 64-bit stream DMA, hw/top/rtl/pl_match_top.sv),
// written only against the device interface and the constants generated from hw/ip/match/data/match.regs.json, so
// the same code runs on the board and in the twin.
//
// One Search is one or more accelerator runs. The train set is cut into tiles of at most the on-chip capacity
// (the IP's TRAIN_WORDS register), the queries into chunks that fit the DMA's length register; the first chunk of a
// tile streams the tile's rows followed by the queries, later chunks set flags.keep_train and stream queries only.
// Partial k-NN lists of the tiles are merged in ascending train order with the very rule of the golden model
// (hls/match/match_csim.h MergeTile), so the result equals GoldenKnn bit for bit.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "drivers/device/axi_dma.h"
#include "drivers/device/device.h"
#include "sw/match/knn_types.h"

namespace covis::drivers {

struct MatchDriverOptions {
  std::string accel_device = "match_accel";
  std::string dma_device = "match_dma";
  AxiDmaOptions dma;
  std::chrono::microseconds timeout{200'000};  // per accelerator run (one tile x one query chunk)
  int max_tile_rows = 0;                       // > 0: never more train rows per run (tests the tiling)

  void Check() const;  // InputError naming the field
};

// What one Search cost. Cycles only in the twin: every fabric clock from the first register access of the call to
// the last one, transfers and tiles included.
struct MatchRunStats {
  uint64_t cycles = 0;
  double clock_hz = 0.0;
  double wall_seconds = 0.0;
  uint64_t core_cycles = 0;  // sum of the IP's CYCLES register (start to done) over the runs
  int runs = 0;              // accelerator runs
  int train_uploads = 0;     // runs that streamed train rows (the others searched the train set kept on chip)
};

class MatchDriver {
 public:
  // Opens both devices and checks the IP's ID and VERSION registers: DeviceError on a mismatch.
  MatchDriver(Platform& platform, const MatchDriverOptions& options);

  // Whether the IP takes this metric, descriptor size and k (Hamming 1..32 bytes, squared L2 1..352, k 1..4).
  static bool Supports(match::Metric metric, int dims, int k);

  // Exact k-NN of every query row against `train` (GoldenKnn's tie rule and no-neighbour slots). `train_key`
  // names the train set for keep_train across calls: a non-zero key equal to the last call's, with a train set
  // that fits on chip in one tile, streams the queries only. InputError for a request the IP does not take
  // (checked first); DeviceError for a transfer the DMA cannot do (checked before any register is touched), a
  // timeout, a bus or DMA error, a STATUS bit or a malformed result (each naming the address).
  match::KnnResult Search(match::Metric metric, const match::DescriptorView& query,
                          const match::DescriptorView& train, int k, uint64_t train_key = 0);

  // Back to a known state after a fault: DMA soft reset, interrupt acknowledged; the on-chip train set is
  // considered lost.
  void SoftReset();
  // The caller reset the fabric (PL reset line): the on-chip train set is lost.
  void ForgetChip() { chip_key_ = 0; }

  uint32_t version() const { return version_; }
  uint32_t lanes() const { return lanes_; }
  uint32_t train_words() const { return train_words_; }
  // Train rows one run can hold for this metric and size.
  int TileRows(match::Metric metric, int dims) const;
  const MatchRunStats& last_run() const { return last_run_; }

 private:
  struct Run;
  void RunOnce(const Run& run, std::vector<uint64_t>* beats_out);

  Platform& platform_;
  MatchDriverOptions options_;
  std::unique_ptr<Device> accel_, dma_device_;
  std::unique_ptr<AxiDma> dma_;
  uint32_t version_ = 0, lanes_ = 0, train_words_ = 0;
  uint64_t chip_key_ = 0;  // train_key of what the IP's train memory holds (0 = unknown)
  MatchRunStats last_run_;
};

}  // namespace covis::drivers
