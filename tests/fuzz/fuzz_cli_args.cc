// The command line parser every covis command uses (sw/cli/args.h): option words from the input (split at NUL
// bytes) against a command's option set, then every typed getter. A value returned is inside its declared range;
// anything else is an InputError.
#include <set>
#include <string>
#include <vector>

#include "sw/cli/args.h"
#include "sw/core/error.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;
using namespace covis::cli;

namespace {

template <typename Get>
void Try(Get get) {
  try {
    get();
  } catch (const covis::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> words;
  std::string_view rest = covis::fuzz::AsText(data, size);
  while (!rest.empty() && words.size() < 64) {
    const size_t nul = rest.find('\0');
    words.emplace_back(rest.substr(0, nul));
    rest = nul == std::string_view::npos ? std::string_view() : rest.substr(nul + 1);
  }
  static const std::set<std::string> options = {"--threads", "--ratio", "--size", "--gpio", "--accel", "--seed"};
  static const std::set<std::string> flags = {"--force", "--cross-check"};
  try {
    const Args args(words, options, flags);
    constexpr Range<int> threads{0, 256};
    constexpr Range<double> ratio{0.0, 1.0};
    Try([&] {
      const int n = args.GetInt("--threads", 1, threads);
      Expect(n >= threads.min && n <= threads.max, "GetInt within its range");
    });
    Try([&] {
      const int seed = args.GetInt("--seed", 0, kSeedRange);
      Expect(seed >= 0, "seeds are not negative");
    });
    Try([&] {
      const double r = args.GetDouble("--ratio", 0.8, ratio);
      Expect(r >= ratio.min && r <= ratio.max, "GetDouble within its range");
    });
    Try([&] {
      const Size2 s = args.GetSize("--size", {640, 480}, {16, 4096});
      Expect(s.width >= 16 && s.width <= 4096 && s.height >= 16 && s.height <= 4096, "GetSize within its range");
    });
    Try([&] {
      const std::vector<int> list = args.GetIntList("--gpio", 2, {0, 99999});
      Expect(list.empty() || list.size() == 2, "GetIntList gives the count asked for");
      for (const int v : list) Expect(v >= 0 && v <= 99999, "GetIntList within its range");
    });
    Try([&] {
      const std::string choice = args.GetChoice("--accel", {"auto", "off", "sim", "board"}, "auto");
      Expect(choice == "auto" || choice == "off" || choice == "sim" || choice == "board", "GetChoice is a choice");
    });
    Try([&] { (void)args.Require("--accel"); });
  } catch (const covis::InputError&) {
  }
  return 0;
}
