#include "abi/messages.hpp"

#include <atomic>
#include <cstdio>

namespace ver::abi {
namespace {

std::atomic<ver_logmes_fn> g_logmes{nullptr};
std::atomic<ver_bombed_fn> g_bombed{nullptr};
std::atomic<ver_faterr_fn> g_faterr{nullptr};

int printable_length(std::string_view s) {
  constexpr std::size_t kMax = 1u << 30;
  return static_cast<int>(s.size() < kMax ? s.size() : kMax);
}

void to_stderr(std::string_view prefix, std::string_view msg) noexcept {
  std::fprintf(stderr, "ver: %.*s%.*s\n", printable_length(prefix), prefix.data(),
               printable_length(msg), msg.data());
}

}  // namespace

void set_messengers(ver_logmes_fn logmes, ver_bombed_fn bombed, ver_faterr_fn faterr) noexcept {
  g_logmes.store(logmes, std::memory_order_release);
  g_bombed.store(bombed, std::memory_order_release);
  g_faterr.store(faterr, std::memory_order_release);
}

void log_message(std::string_view msg) noexcept {
  if (const ver_logmes_fn f = g_logmes.load(std::memory_order_acquire)) {
    f(msg.data(), msg.size());
  } else {
    to_stderr("", msg);
  }
}

void bombed(std::string_view msg) noexcept {
  if (const ver_bombed_fn f = g_bombed.load(std::memory_order_acquire)) {
    f(msg.data(), msg.size());
  } else {
    to_stderr("error: ", msg);
  }
}

void fatal(std::string_view iam, std::string_view msg) noexcept {
  if (const ver_faterr_fn f = g_faterr.load(std::memory_order_acquire)) {
    f(iam.data(), msg.data(), iam.size(), msg.size());
  } else {
    std::fprintf(stderr, "ver: fatal error in %.*s: %.*s\n", printable_length(iam), iam.data(),
                 printable_length(msg), msg.data());
  }
}

}  // namespace ver::abi
