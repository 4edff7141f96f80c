#pragma once

// The exact software engine ("bf"): the ARM fallback and the host baseline. Equal to GoldenKnn bit for bit, but
// written for speed: Hamming on 64-bit words with hardware popcount, squared L2 as |q|^2 + |t|^2 - 2 q.t with
// exact integer dot products, train processed in cache-sized tiles shared by a block of queries.

#include <memory>

#include "sw/match/knn_engine.h"

namespace covis::match {

struct BfEngineOptions {
  int train_tile = 1024;  // train rows per tile (Hamming: 32 KiB at 32 bytes)
  int query_block = 8;    // queries sharing one pass over a tile

  void Check() const;  // throws covis::InputError unless both are in 1..1<<20
};

std::unique_ptr<KnnEngine> CreateBfEngine(const BfEngineOptions& options = {});

}  // namespace covis::match
