#pragma once

// Engines that live outside covis_match (the Verilator twin in sim/match, the board driver in drivers/match)
// register a factory here under the backend name ("sim", "board"), so covis_match never links them. Register from
// a source file that is compiled into the executable itself (target_sources), not into a static library, so the
// linker cannot drop the registration:
//   COVIS_REGISTER_KNN_ENGINE("sim", [] { return covis::sim::CreateMatchSimEngine(); });

#include <functional>
#include <memory>
#include <string>

#include "sw/match/knn_engine.h"

namespace covis::match {

// A factory throws covis::DeviceError when its accelerator is not reachable (no board, no UIO device).
using KnnEngineFactory = std::function<std::unique_ptr<KnnEngine>()>;

void RegisterKnnEngine(const std::string& backend, KnnEngineFactory factory);

// The registered factory, or an empty function.
KnnEngineFactory FindKnnEngine(const std::string& backend);

struct KnnEngineRegistration {
  KnnEngineRegistration(const std::string& backend, KnnEngineFactory factory) {
    RegisterKnnEngine(backend, std::move(factory));
  }
};

}  // namespace covis::match

#define COVIS_KNN_CONCAT2(a, b) a##b
#define COVIS_KNN_CONCAT(a, b) COVIS_KNN_CONCAT2(a, b)
#define COVIS_REGISTER_KNN_ENGINE(backend, factory) \
  static const ::covis::match::KnnEngineRegistration COVIS_KNN_CONCAT(covis_knn_engine_, __LINE__)(backend, factory)
