#pragma once
// Driver of the matcher accelerator (hw/ip/match match_accel behind a 64-bit stream DMA, hw/top/rtl/pl_match_top.sv),
// written only against the device interface and the constants generated from hw/ip/match/data/match.regs.json, so
// the same code runs on the board and in the twin. It speaks the IP's records (match_records.h): byte rows, a
// metric and k in, neighbour lists out.
//
// One Search is one or more accelerator runs. The train set is cut into tiles of at most the on-chip capacity
// (the IP's TRAIN_WORDS register), the queries into chunks that fit the DMA's length register; the first chunk of a
// tile streams the tile's rows followed by the queries, later chunks set flags.keep_train and stream queries only.
// The lists of the tiles are merged in ascending train order (match::MergeTile), so the result equals one exact
// search over the whole train set.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/device/axi_dma.h"
#include "drivers/device/device.h"
#include "drivers/device/ip_identity.h"
#include "drivers/match/match_records.h"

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

// The device-tree compatible of match_accel with this driver's register-map major ("covis,match-accel-2").
std::string MatchAccelCompatible();

class MatchDriver {
 public:
  // Opens both devices and identifies them (ip_identity.h): the hand RTL by its ID and VERSION registers, a Vitis
  // export of match_accel by its device-tree compatible, LANES and TRAIN_WORDS from the node's "covis,lanes" and
  // "covis,train-words" when the registers read 0. DeviceError on a mismatch (another bitstream, a register map
  // this driver does not know, or a node naming another IP). Leaves the IP's interrupt acknowledged, its stale
  // events dropped and the line enabled, whatever an earlier process left behind.
  MatchDriver(Platform& platform, const MatchDriverOptions& options);

  // A key no other train set of this process has, for Search's `train_key`.
  static uint64_t NewTrainKey();

  // Exact k-NN of every query row against `train`. `train_key` (from NewTrainKey, 0 = none) names the train set:
  // when the last run on this platform's IP, by any driver, left the train set of the same key on chip (it fitted
  // one tile), only the queries are streamed. InputError for a request the IP does not take (checked first);
  // DeviceError for a transfer the DMA cannot do (checked before any register is touched), a timeout, a bus or DMA
  // error, a STATUS bit or a malformed result (each naming the address).
  match::NeighbourLists Search(match::Metric metric, const match::ByteRows& query, const match::ByteRows& train, int k,
                               uint64_t train_key = 0);

  // Back to a known state after a fault: DMA soft reset, interrupt acknowledged; the on-chip train set is
  // considered lost.
  void SoftReset();
  // The caller reset the fabric (PL reset line): the on-chip train set is lost.
  void ForgetChip();

  uint32_t version() const { return version_; }  // 0 for a Vitis export (no VERSION register)
  const IdentifiedIp& identity() const { return identity_; }
  uint32_t lanes() const { return lanes_; }
  uint32_t train_words() const { return train_words_; }
  // Train rows one run can hold for this metric and size.
  int TileRows(match::Metric metric, int dims) const;
  const MatchRunStats& last_run() const { return last_run_; }

 private:
  struct Run;
  void RunOnce(const Run& run, std::vector<uint64_t>* beats_out);
  void RearmInterrupt();

  Platform& platform_;
  MatchDriverOptions options_;
  std::unique_ptr<Device> accel_, dma_device_;
  std::unique_ptr<AxiDma> dma_;
  IdentifiedIp identity_;
  uint32_t version_ = 0, lanes_ = 0, train_words_ = 0;
  MatchRunStats last_run_;
};

}  // namespace covis::drivers
