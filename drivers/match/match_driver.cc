#include "drivers/match/match_driver.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "drivers/device/ip_identity.h"
#include "regs/match_regs.h"

namespace covis::drivers {

namespace regs = covis::regs::match;
using match::ByteRows;
using match::Metric;
using match::Neighbour;
using match::NeighbourLists;

std::string MatchAccelCompatible() { return "covis,match-accel-" + std::to_string(regs::kVersionMajor); }

namespace {

IpIdentity MatchAccelIdentity() {
  return IpIdentity{regs::kId, regs::kIdValue, "MATC", regs::kVersion, regs::kVersionMajor, MatchAccelCompatible()};
}

// PG021 has no ID register: only the node can say what the slot holds.
IpIdentity DmaIdentity() { return IpIdentity{0, 0, "AXI DMA", 0, 0, kAxiDmaCompatible}; }

// What the train memory of the IP behind each platform holds: the key of the train set the last run left on chip,
// 0 when unknown. Kept per platform, not per driver: the engines sharing one accelerator each drive the same IP,
// and every run replaces what another driver left there.
struct ChipContents {
  std::mutex mutex;
  std::map<const Platform*, uint64_t> key;
};

ChipContents& Chips() {
  static ChipContents chips;
  return chips;
}

uint64_t ChipKey(const Platform& platform) {
  ChipContents& chips = Chips();
  std::lock_guard<std::mutex> lock(chips.mutex);
  auto it = chips.key.find(&platform);
  return it == chips.key.end() ? 0 : it->second;
}

void SetChipKey(const Platform& platform, uint64_t key) {
  ChipContents& chips = Chips();
  std::lock_guard<std::mutex> lock(chips.mutex);
  chips.key[&platform] = key;
}

std::string StatusText(uint32_t status) {
  const std::pair<uint32_t, const char*> bits[] = {
      {regs::kStatusBadNTrain, "bad_n_train"}, {regs::kStatusBadNQuery, "bad_n_query"},
      {regs::kStatusBadK, "bad_k"},            {regs::kStatusBadMetric, "bad_metric"},
      {regs::kStatusBadDims, "bad_dims"},      {regs::kStatusTrainTooLarge, "train_too_large"},
      {regs::kStatusNoTrain, "no_train"},      {regs::kStatusFraming, "framing"}};
  std::string names;
  for (const auto& [bit, name] : bits) {
    if (status & bit) names += std::string(names.empty() ? "" : " ") + name;
  }
  return Hex(status) + (names.empty() ? "" : " (" + names + ")");
}

}  // namespace

void MatchDriverOptions::Check() const {
  if (accel_device.empty() || dma_device.empty()) throw InputError("matcher driver: device names must not be empty");
  if (timeout.count() <= 0) throw InputError("matcher driver: timeout must be positive");
  if (max_tile_rows < 0) throw InputError("matcher driver: max_tile_rows must be >= 0, got " + std::to_string(max_tile_rows));
  dma.Check();
}

// One accelerator run: a train tile (or the one kept on chip) against a chunk of queries.
struct MatchDriver::Run {
  Metric metric;
  int dims;
  int k;
  int train_first;  // global index of the tile's first row
  int train_rows;   // rows of the tile (searched, whether streamed or kept)
  bool keep_train;
  int query_first;
  int query_rows;
  DmaBuffer* src;
  size_t src_bytes;
  DmaBuffer* out;
};

MatchDriver::MatchDriver(Platform& platform, const MatchDriverOptions& options)
    : platform_(platform), options_(options) {
  options_.Check();
  accel_ = platform_.Open(options_.accel_device);
  dma_device_ = platform_.Open(options_.dma_device);
  identity_ = IdentifyIp(*accel_, MatchAccelIdentity());
  version_ = identity_.version;
  lanes_ = IpParameter(*accel_, regs::kLanes, "covis,lanes", "LANES");
  train_words_ = IpParameter(*accel_, regs::kTrainWords, "covis,train-words", "TRAIN_WORDS");
  if (train_words_ > (1u << 24)) {
    throw DeviceError(DeviceWhere(*accel_) + ": implausible build parameter TRAIN_WORDS " + std::to_string(train_words_));
  }
  IdentifyIp(*dma_device_, DmaIdentity());
  dma_ = std::make_unique<AxiDma>(*dma_device_, options_.dma, platform_.dma_region());
  dma_->Reset();
  // The driver waits for the DMA's S2MM interrupt, then for the IP's done interrupt.
  accel_->Write32(regs::kGie, 1);
  accel_->Write32(regs::kIer, regs::kIrqDone);
  RearmInterrupt();
  SetChipKey(platform_, 0);
}

uint64_t MatchDriver::NewTrainKey() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1);
}

int MatchDriver::TileRows(Metric metric, int dims) const {
  int rows = match::TileRows(metric, dims, static_cast<int>(train_words_));
  if (options_.max_tile_rows > 0) rows = std::min(rows, options_.max_tile_rows);
  return rows;
}

void MatchDriver::SoftReset() {
  ForgetChip();
  dma_->Reset();
  RearmInterrupt();
}

// A done that an earlier process (or a run that timed out) left set would hold the level line high, and UIO
// masks the line after counting its event until it is enabled again: acknowledge at the IP first, then drop the
// counted event, then unmask.
void MatchDriver::RearmInterrupt() {
  accel_->Write32(regs::kIsr, accel_->Read32(regs::kIsr));  // toggle-on-write: clears what was set
  accel_->DiscardInterrupts();
  accel_->EnableInterrupt();
}

void MatchDriver::ForgetChip() { SetChipKey(platform_, 0); }

NeighbourLists MatchDriver::Search(Metric metric, const ByteRows& query, const ByteRows& train, int k,
                                   uint64_t train_key) {
  const int dims = match::CheckSearch(metric, query, train, k, "matcher accelerator");
  const bool empty = query.rows == 0 || train.rows == 0;  // nothing to ask the IP (it refuses n = 0)
  NeighbourLists total(k, query.rows);
  last_run_ = MatchRunStats{};
  if (empty) return total;

  // Every size is settled before the first register access.
  const int words = match::BeatsPerRow(metric, dims);
  const size_t beat_limit = dma_->max_transfer_bytes() / 8;
  int tile_rows = TileRows(metric, dims);
  if (static_cast<size_t>(words) * 2 > beat_limit) {
    throw DeviceError(DeviceWhere(*dma_device_) + ": the DMA's " + std::to_string(options_.dma.length_bits) +
                      "-bit length register (at most " + std::to_string(dma_->max_transfer_bytes()) +
                      " bytes) cannot carry one train row and one query of " +
                      std::to_string(words * 8) + " bytes each; build the DMA with a wider length register");
  }
  tile_rows = static_cast<int>(std::min<size_t>(static_cast<size_t>(tile_rows), beat_limit / words - 1));
  tile_rows = std::min(tile_rows, train.rows);
  const int tiles = (train.rows + tile_rows - 1) / tile_rows;
  const size_t query_room = beat_limit / words - static_cast<size_t>(tile_rows);
  const int chunk_rows = static_cast<int>(
      std::min<size_t>({static_cast<size_t>(query.rows), query_room, beat_limit / static_cast<size_t>(k)}));
  const size_t src_capacity = (static_cast<size_t>(tile_rows) + chunk_rows) * words * 8;
  const size_t out_capacity = static_cast<size_t>(chunk_rows) * k * 8;
  auto src = platform_.Allocate(src_capacity, 64);
  auto out = platform_.Allocate(out_capacity, 64);
  dma_->CheckTransfer(*src, src_capacity, "matcher input");
  dma_->CheckTransfer(*out, out_capacity, "matcher result");

  const auto counters_before = platform_.Counters();
  const auto wall_before = std::chrono::steady_clock::now();
  const bool reuse_chip = tiles == 1 && train_key != 0 && train_key == ChipKey(platform_);
  std::vector<uint64_t> beats;
  for (int tile = 0; tile < tiles; ++tile) {
    const int first = tile * tile_rows;
    const int n = std::min(tile_rows, train.rows - first);
    for (int q0 = 0; q0 < query.rows; q0 += chunk_rows) {
      Run run{metric, dims, k, first, n, reuse_chip || q0 > 0, q0, std::min(chunk_rows, query.rows - q0),
              src.get(), 0, out.get()};
      beats.clear();
      if (!run.keep_train) match::PackRows(train, metric, first, n, &beats);
      match::PackRows(query, metric, q0, run.query_rows, &beats);
      run.src_bytes = beats.size() * 8;
      std::memcpy(src->data(), beats.data(), run.src_bytes);  // the beats are little-endian, as ARM and x86 are
      src->SyncForDevice();
      SetChipKey(platform_, 0);  // until this run has completed
      RunOnce(run, &beats);
      for (int q = 0; q < run.query_rows; ++q) {
        Neighbour* best = &total.At(q0 + q, 0);
        for (int r = 0; r < k; ++r) {
          const Neighbour n = match::UnpackNeighbour(beats[static_cast<size_t>(q) * k + r]);
          if (n.train == match::kNoTrain) break;
          match::InsertNeighbour(best, k, n.train, n.distance);
        }
      }
      ++last_run_.runs;
      if (!run.keep_train) ++last_run_.train_uploads;
      if (tiles == 1) SetChipKey(platform_, train_key);
    }
  }
  last_run_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_before).count();
  if (const auto after = platform_.Counters(); after && counters_before) {
    last_run_.cycles = after->cycles - counters_before->cycles;
    last_run_.clock_hz = after->clock_hz;
    last_run_.wall_seconds = after->wall_seconds - counters_before->wall_seconds;
  }
  return total;
}

void MatchDriver::RunOnce(const Run& run, std::vector<uint64_t>* beats_out) {
  const size_t out_bytes = static_cast<size_t>(run.query_rows) * run.k * 8;
  accel_->Write32(regs::kNTrain, run.keep_train ? 0u : static_cast<uint32_t>(run.train_rows));
  accel_->Write32(regs::kNQuery, static_cast<uint32_t>(run.query_rows));
  accel_->Write32(regs::kK, static_cast<uint32_t>(run.k));
  accel_->Write32(regs::kMetric, static_cast<uint32_t>(run.metric));
  accel_->Write32(regs::kDims, static_cast<uint32_t>(run.dims));
  accel_->Write32(regs::kTrainBase, static_cast<uint32_t>(run.train_first));
  accel_->Write32(regs::kFlags, run.keep_train ? regs::kFlagsKeepTrain : 0u);
  dma_->StartS2mm(*run.out, out_bytes);
  accel_->Write32(regs::kCtrl, regs::kCtrlStart);
  dma_->StartMm2s(*run.src, run.src_bytes);

  size_t received = 0;
  try {
    received = dma_->WaitS2mm(options_.timeout);
  } catch (const DeviceError& e) {
    // Say what the IP was doing; the registers may be unreachable too after a bus fault.
    std::string ip;
    try {
      ip = "; " + DeviceWhere(*accel_) + " CTRL " + Hex(accel_->Read32(regs::kCtrl)) + ", STATUS " +
           StatusText(accel_->Read32(regs::kStatus));
    } catch (const DeviceError& e2) {
      ip = std::string("; ") + e2.what();
    }
    throw DeviceError(std::string(e.what()) + ip);
  }
  // The results are in memory; ap_done rises once the last result beat was accepted.
  if (!accel_->WaitInterrupt(options_.timeout)) {
    throw DeviceError(DeviceWhere(*accel_) + ": results arrived but the IP did not signal done (CTRL " +
                      Hex(accel_->Read32(regs::kCtrl)) + ")");
  }
  const uint32_t isr = accel_->Read32(regs::kIsr);
  accel_->Write32(regs::kIsr, isr);  // toggle-on-write: clears what was set
  accel_->EnableInterrupt();
  // The line carries done only (IER): a wake without it is not the end of this run, and STATUS may be another's.
  if (!(isr & regs::kIrqDone)) {
    throw DeviceError(DeviceWhere(*accel_) + ": interrupt without the done bit (ISR " + Hex(isr) + ", CTRL " +
                      Hex(accel_->Read32(regs::kCtrl)) + ")");
  }
  const uint32_t status = accel_->Read32(regs::kStatus);
  last_run_.core_cycles += accel_->Read32(regs::kCycles);
  if (status != 0) {
    throw DeviceError(DeviceWhere(*accel_) + ": status register " + StatusText(status) + " after a run of " +
                      std::to_string(run.train_rows) + " train rows (first " + std::to_string(run.train_first) +
                      (run.keep_train ? ", kept on chip" : "") + ") x " + std::to_string(run.query_rows) + " queries");
  }
  dma_->CheckMm2sDone();  // a clean run read every train row and query
  if (received != out_bytes) {
    throw DeviceError(DeviceWhere(*dma_device_) + ": DMA wrote " + std::to_string(received) + " result bytes to " +
                      Hex(run.out->bus_address()) + ", expected " + std::to_string(out_bytes) + " (" +
                      std::to_string(run.query_rows) + " queries x k " + std::to_string(run.k) + " x 8)");
  }
  run.out->SyncForCpu();
  beats_out->resize(static_cast<size_t>(run.query_rows) * run.k);
  std::memcpy(beats_out->data(), run.out->data(), out_bytes);

  // A result that cannot come from this tile is a transfer or memory fault, not a neighbour.
  const uint64_t max_distance = match::MaxDistance(run.metric, run.dims);
  for (int q = 0; q < run.query_rows; ++q) {
    for (int r = 0; r < run.k; ++r) {
      const size_t i = static_cast<size_t>(q) * run.k + r;
      const uint64_t beat = (*beats_out)[i];
      const Neighbour e = match::UnpackNeighbour(beat);
      bool ok;
      if (r >= run.train_rows) {
        // The IP writes an empty slot as all ones; an index of all ones beside another distance is corrupt.
        ok = beat == match::kNoNeighbourBeat;
      } else {
        ok = e.train >= run.train_first && e.train < run.train_first + run.train_rows && e.distance <= max_distance;
        if (ok && r > 0) {
          const Neighbour p = match::UnpackNeighbour((*beats_out)[i - 1]);
          ok = p.distance < e.distance || (p.distance == e.distance && p.train < e.train);
          for (int s = 0; ok && s < r; ++s) ok = match::UnpackNeighbour((*beats_out)[i - r + s]).train != e.train;
        }
      }
      if (!ok) {
        throw DeviceError(DeviceWhere(*accel_) + ": result beat " + std::to_string(i) + " at " +
                          Hex(run.out->bus_address() + 8 * i) + " (" + Hex(beat >> 32) + ":" +
                          Hex(beat & 0xFFFF'FFFFu) + ") is not rank " + std::to_string(r) + " of query " +
                          std::to_string(run.query_first + q) + " against train rows " +
                          std::to_string(run.train_first) + ".." + std::to_string(run.train_first + run.train_rows - 1));
      }
    }
  }
}

}  // namespace covis::drivers
