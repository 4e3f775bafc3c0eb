#pragma once
// One function per piece of a run says what state it keeps, for both directions: a
// checkpoint writes it (saving), a restart reads it back in the same order (loading). Every
// value goes in at its full bits, so a restarted run continues as if never stopped
// (docs/output.md, "Checkpoints and restart"). Named sections and recorded sizes let a
// restart tell which piece does not fit, rather than read garbage.
//
//   void persist(StateArchive& ar) { ar.section("open faces"); ar(t_, columns_, counts_); }
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace bsph {

// The checkpoint's state does not fit the run reading it (another scene, a corrupt file).
class StateMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateArchive {
 public:
  // `reuse`: a buffer from an earlier checkpoint (release()), so that its memory is not
  // mapped afresh, page faults and all, each time.
  static StateArchive saving(std::string reuse = {}) {
    reuse.clear();
    return StateArchive(true, std::move(reuse), {});
  }
  // Reads `bytes` in place (no copy of a large state): they must outlive the archive.
  static StateArchive loading(std::string_view bytes) { return StateArchive(false, {}, bytes); }

  bool is_loading() const { return !save_; }
  const std::string& bytes() const { return buf_; }
  std::string release() { return std::move(buf_); }
  bool at_end() const { return pos_ == in_.size(); }

  // Marks where a piece's state begins; loading, the name read must be the one expected.
  void section(std::string_view name) {
    std::string got(name);
    one(got);
    if (!save_ && got != name)
      throw StateMismatch("expected the state of " + std::string(name) + " but found that of " + got);
    where_ = std::string(name);
  }

  // A value fixed by the scene (a count, a setting): saving, it is recorded; loading, the
  // recorded one must equal the run's.
  template <class T>
  void expect(const T& value, std::string_view what) {
    T got = value;
    one(got);
    if (!save_ && !(got == value))
      throw StateMismatch(where_ + ": " + std::string(what) + " differs between the checkpoint and this run");
  }

  template <class... T>
  void operator()(T&... values) {
    (one(values), ...);
  }

 private:
  StateArchive(bool save, std::string out, std::string_view in) : save_(save), buf_(std::move(out)), in_(in) {}

  void raw(void* p, std::size_t n) {
    if (save_) {
      buf_.append(static_cast<const char*>(p), n);
      return;
    }
    if (n > in_.size() - pos_) throw StateMismatch("the checkpoint ends inside the state of " + where_);
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }
  std::uint64_t count(std::size_t n) {
    std::uint64_t k = n;
    raw(&k, sizeof k);
    if (!save_ && k > in_.size()) throw StateMismatch("a size in the state of " + where_ + " is out of range");
    return k;
  }

  template <class T>
  void one(T& v) {
    if constexpr (requires { v.persist(*this); }) {
      v.persist(*this);
    } else if constexpr (requires { T::SizeAtCompileTime; v.data(); }) {  // a fixed-size Eigen vector (sph/vec.hpp)
      static_assert(T::SizeAtCompileTime > 0);
      raw(v.data(), sizeof(typename T::Scalar) * T::SizeAtCompileTime);
    } else if constexpr (std::is_trivially_copyable_v<T>) {
      raw(&v, sizeof v);
    } else {
      items(v);
    }
  }
  void items(std::string& s) {
    s.resize(count(s.size()));
    raw(s.data(), s.size());
  }
  template <class T>
  void items(std::vector<T>& v) {
    v.resize(count(v.size()));
    if constexpr (std::is_trivially_copyable_v<T> && !requires(T t) { t.persist(*this); }) {
      raw(v.data(), v.size() * sizeof(T));
    } else {
      for (auto& x : v) one(x);
    }
  }
  template <class T, std::size_t N>
  void items(std::array<T, N>& a) {
    for (auto& x : a) one(x);
  }

  bool save_;
  std::string buf_;      // saving: what was written
  std::string_view in_;  // loading: what is read
  std::size_t pos_ = 0;
  std::string where_ = "the header";
};

}  // namespace bsph
