#pragma once
// The few Vitis HLS types the kernels use (hls::stream, ap_uint, ap_axiu), so that the kernels build as plain
// C++ C-simulation here. Under Vitis HLS (__SYNTHESIS__, or COVIS_USE_VENDOR_HLS_HEADERS for a vendor C-sim)
// the vendor headers are used instead and this shim is not compiled.
//
// The shim offers only members ap_int.h / ap_axi_sdata.h / hls_stream.h have, so a kernel that compiles here
// compiles under Vitis (hls_compat_test holds the ones the shim once had and the vendor has not). Limits:
// ap_uint/ap_int up to 64 bits, wrap-around arithmetic only (no ap_fixed, no saturation modes); wider words are
// built from arrays of ap_uint<64>.

#if defined(__SYNTHESIS__) || defined(COVIS_USE_VENDOR_HLS_HEADERS)
#include <ap_axi_sdata.h>
#include <ap_int.h>
#include <hls_stream.h>
#else

#include <cstddef>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <type_traits>

template <int W>
class ap_uint;

// What ap_int.h's ap_range_ref / ap_bit_ref do for the kernels: a range or bit of a word, read as a value and
// written by assignment (`x.range(63, 32) = v`, `x(7, 0) = p`, `x[3] = b`).
template <int W>
class ap_range_ref {
 public:
  constexpr ap_range_ref(ap_uint<W>& word, int hi, int lo) : word_(word), hi_(hi), lo_(lo) {}
  constexpr operator uint64_t() const { return word_.range_value(hi_, lo_); }
  constexpr uint64_t to_uint64() const { return word_.range_value(hi_, lo_); }
  constexpr ap_range_ref& operator=(uint64_t value) {
    word_.assign_range(hi_, lo_, value);
    return *this;
  }
  constexpr ap_range_ref& operator=(const ap_range_ref& other) { return *this = static_cast<uint64_t>(other); }

 private:
  ap_uint<W>& word_;
  int hi_, lo_;
};

template <int W>
class ap_uint {
  static_assert(W >= 1 && W <= 64, "the C-sim shim supports ap_uint<1..64>");

 public:
  using storage = uint64_t;

  constexpr ap_uint() = default;
  template <typename T, typename = std::enable_if_t<std::is_integral_v<T>>>
  constexpr ap_uint(T v) : v_(static_cast<storage>(v) & kValueMask) {}
  template <int W2>
  constexpr ap_uint(const ap_uint<W2>& o) : v_(o.to_uint64() & kValueMask) {}
  template <int W2>
  constexpr ap_uint(const ap_range_ref<W2>& r) : v_(r.to_uint64() & kValueMask) {}

  constexpr operator storage() const { return v_; }
  constexpr storage to_uint64() const { return v_; }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(v_); }
  constexpr int to_int() const { return static_cast<int>(v_); }

  // Bit select and range select (hi >= lo), as ap_int.h names them.
  constexpr bool operator[](int bit) const { return (v_ >> bit) & 1u; }
  constexpr ap_range_ref<W> operator[](int bit) { return ap_range_ref<W>(*this, bit, bit); }
  constexpr storage range(int hi, int lo) const { return Extract(v_, hi, lo); }
  constexpr ap_range_ref<W> range(int hi, int lo) { return ap_range_ref<W>(*this, hi, lo); }
  constexpr storage operator()(int hi, int lo) const { return Extract(v_, hi, lo); }
  constexpr ap_range_ref<W> operator()(int hi, int lo) { return ap_range_ref<W>(*this, hi, lo); }

  template <typename T>
  constexpr ap_uint& operator+=(T o) { v_ = (v_ + static_cast<storage>(o)) & kValueMask; return *this; }
  template <typename T>
  constexpr ap_uint& operator-=(T o) { v_ = (v_ - static_cast<storage>(o)) & kValueMask; return *this; }
  template <typename T>
  constexpr ap_uint& operator|=(T o) { v_ = (v_ | static_cast<storage>(o)) & kValueMask; return *this; }
  template <typename T>
  constexpr ap_uint& operator&=(T o) { v_ = (v_ & static_cast<storage>(o)) & kValueMask; return *this; }
  template <typename T>
  constexpr ap_uint& operator^=(T o) { v_ = (v_ ^ static_cast<storage>(o)) & kValueMask; return *this; }
  constexpr ap_uint& operator++() { v_ = (v_ + 1) & kValueMask; return *this; }
  constexpr ap_uint operator++(int) { ap_uint old = *this; ++*this; return old; }

 private:
  friend class ap_range_ref<W>;
  constexpr storage range_value(int hi, int lo) const { return Extract(v_, hi, lo); }
  constexpr void assign_range(int hi, int lo, storage value) {
    const storage mask = Ones(hi - lo + 1) << lo;
    v_ = ((v_ & ~mask) | ((value << lo) & mask)) & kValueMask;
  }
  static constexpr storage Ones(int n) { return n >= 64 ? ~storage{0} : ((storage{1} << n) - 1); }
  static constexpr storage Extract(storage v, int hi, int lo) { return (v >> lo) & Ones(hi - lo + 1); }
  // Not part of ap_int.h's interface: a kernel that needs the all-ones value writes it (e.g. `ap_uint<W>(-1)`).
  static constexpr storage kValueMask = Ones(W);
  storage v_ = 0;
};

template <int W>
class ap_int {
  static_assert(W >= 1 && W <= 64, "the C-sim shim supports ap_int<1..64>");

 public:
  constexpr ap_int() = default;
  template <typename T, typename = std::enable_if_t<std::is_integral_v<T>>>
  constexpr ap_int(T v) : v_(Wrap(static_cast<int64_t>(v))) {}
  constexpr operator int64_t() const { return v_; }
  constexpr int to_int() const { return static_cast<int>(v_); }

 private:
  static constexpr int64_t Wrap(int64_t v) {
    if constexpr (W == 64) {
      return v;
    } else {
      const uint64_t mask = (uint64_t{1} << W) - 1;
      uint64_t u = static_cast<uint64_t>(v) & mask;
      if (u >> (W - 1)) u |= ~mask;  // sign-extend
      return static_cast<int64_t>(u);
    }
  }
  int64_t v_ = 0;
};

// AXI4-Stream beat with side channels, as in ap_axi_sdata.h. The vendor's struct leaves keep and strb as a kernel
// sets them (uninitialised otherwise); here they start at 0, so a top that does not set them all ones, as the RTL
// drives them and an S2MM DMA needs them, is caught by the C-sim's readers (sim/*_csim.cc check every beat).
template <int D, int U, int TI, int TD>
struct ap_axiu {
  ap_uint<D> data;
  ap_uint<(D + 7) / 8> keep = 0;
  ap_uint<(D + 7) / 8> strb = 0;
  ap_uint<(U > 0 ? U : 1)> user;
  ap_uint<1> last;
  ap_uint<(TI > 0 ? TI : 1)> id;
  ap_uint<(TD > 0 ? TD : 1)> dest;
};

namespace hls {

// Unbounded FIFO. Reading an empty stream is a kernel bug (in hardware it would block forever), so the shim
// throws instead of hanging; tests turn that into a failure.
template <typename T>
class stream {
 public:
  stream() = default;
  explicit stream(const char* name) : name_(name) {}
  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;

  void write(const T& value) { fifo_.push_back(value); }
  T read() {
    if (fifo_.empty()) throw std::logic_error("hls::stream '" + name_ + "': read from an empty stream");
    T value = fifo_.front();
    fifo_.pop_front();
    return value;
  }
  void read(T& value) { value = read(); }
  bool read_nb(T& value) {
    if (fifo_.empty()) return false;
    value = read();
    return true;
  }
  bool write_nb(const T& value) { write(value); return true; }
  bool empty() const { return fifo_.empty(); }
  bool full() const { return false; }
  size_t size() const { return fifo_.size(); }
  stream& operator<<(const T& value) { write(value); return *this; }
  stream& operator>>(T& value) { read(value); return *this; }

 private:
  std::string name_ = "unnamed";
  std::deque<T> fifo_;
};

}  // namespace hls

#endif
