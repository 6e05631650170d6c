#include "driver_stub/hydro2d/cycle/state_copy2d.hpp"

#include <algorithm>
#include <functional>
#include <utility>

namespace ver::hydro2d {

namespace {

/// Values per piece of a copy (128 kB): the pieces do not depend on the thread count.
constexpr std::size_t kCopyRange = 16384;

using Arrays = std::vector<std::vector<double>*>;

/// The state's node and material arrays, in a fixed order.
Arrays arrays_of(State2d& s) {
  Arrays a{&s.r, &s.z, &s.ur, &s.uz, &s.q};
  for (hydro::MaterialField& f : s.mats)
    for (auto* v : {&f.vol, &f.mass, &f.rho, &f.e, &f.p, &f.T, &f.cs, &f.usm, &f.s, &f.xv})
      a.push_back(v);
  return a;
}

/// *dst[i] = *src[i] for every i, in pieces of kCopyRange values on the pool.
void copy_arrays(const Arrays& dst, const std::vector<const std::vector<double>*>& src,
                 hydro::BlockPool* pool) {
  struct Piece {
    std::size_t array, begin, end;
  };
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const std::size_t n = src[i]->size();
    dst[i]->resize(n);
    for (std::size_t b = 0; b < n; b += kCopyRange)
      pieces.push_back({i, b, std::min(n, b + kCopyRange)});
  }
  const std::function<void(int)> job = [&](int k) {
    const Piece& p = pieces[static_cast<std::size_t>(k)];
    const std::vector<double>& from = *src[p.array];
    std::copy(from.begin() + static_cast<long>(p.begin), from.begin() + static_cast<long>(p.end),
              dst[p.array]->begin() + static_cast<long>(p.begin));
  };
  const int n = static_cast<int>(pieces.size());
  if (pool != nullptr) {
    pool->run(n, job);
  } else {
    for (int k = 0; k < n; ++k) job(k);
  }
}

/// The arrays of a state moved aside while it lives. `put_back`: they return to the same
/// state when it ends (its arrays must still be where they were); otherwise only
/// restore_into puts them anywhere.
class Aside {
 public:
  Aside(State2d& s, bool put_back) : at_(arrays_of(s)), put_back_(put_back) {
    held_.reserve(at_.size());
    for (std::vector<double>* a : at_) held_.push_back(std::move(*a));  // *a is left empty
  }
  ~Aside() {
    if (put_back_) restore_into(at_);
  }
  Aside(const Aside&) = delete;
  Aside& operator=(const Aside&) = delete;
  /// Puts the arrays into `at` (as many as both have).
  void restore_into(const Arrays& at) {
    for (std::size_t i = 0; i < std::min(at.size(), held_.size()); ++i)
      *at[i] = std::move(held_[i]);
    held_.clear();
  }

 private:
  Arrays at_;
  bool put_back_;
  std::vector<std::vector<double>> held_;
};

}  // namespace

void copy_state2d(State2d& dst, State2d& src, hydro::BlockPool* pool) {
  if (&dst == &src) return;
  {
    const Aside src_arrays(src, true);  // src's members stay where they are: back on exit
    Aside dst_storage(dst, false);      // dst's storage, for the copies
    dst = src;                          // everything but the arrays
    dst_storage.restore_into(arrays_of(dst));
  }
  const Arrays to = arrays_of(dst);
  const Arrays from = arrays_of(src);
  copy_arrays(to, std::vector<const std::vector<double>*>(from.begin(), from.end()), pool);
}

void copy_array2d(std::vector<double>& dst, const std::vector<double>& src,
                  hydro::BlockPool* pool) {
  copy_arrays(Arrays{&dst}, {&src}, pool);
}

}  // namespace ver::hydro2d
