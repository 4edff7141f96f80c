#include "sw/match/engine_registry.h"

#include <map>
#include <mutex>

namespace covis::match {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, KnnEngineFactory> factories;
};

Registry& GetRegistry() {
  static Registry registry;  // function-local: safe to use from other translation units' static initialisers
  return registry;
}

}  // namespace

void RegisterKnnEngine(const std::string& backend, KnnEngineFactory factory) {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[backend] = std::move(factory);
}

KnnEngineFactory FindKnnEngine(const std::string& backend) {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.factories.find(backend);
  return it == r.factories.end() ? KnnEngineFactory() : it->second;
}

}  // namespace covis::match
