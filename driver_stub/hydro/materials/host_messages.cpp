#include "driver_stub/hydro/materials/host_messages.hpp"

#include <mutex>
#include <string_view>

#include "abi/ver_abi.h"

namespace ver::hydro {

namespace {

std::mutex& lock() {
  static std::mutex m;
  return m;
}

std::vector<HostMessage>& store() {
  static std::vector<HostMessage> s;
  return s;
}

thread_local std::vector<HostMessage>* t_sink = nullptr;

void add(MessageKind kind, std::string text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.pop_back();
  if (t_sink != nullptr) {
    if (t_sink->size() < 1000) t_sink->push_back(HostMessage{kind, std::move(text)});
    return;
  }
  std::lock_guard<std::mutex> guard(lock());
  if (store().size() < 1000) store().push_back(HostMessage{kind, std::move(text)});
}

extern "C" void hydro_logmes(const char* msg, ver_strlen n) {
  add(MessageKind::kLog, std::string(msg, n));
}
extern "C" void hydro_bombed(const char* msg, ver_strlen n) {
  add(MessageKind::kBombed, std::string(msg, n));
}
extern "C" void hydro_faterr(const char* iam, const char* msg, ver_strlen ni, ver_strlen nm) {
  std::string who(iam, ni);
  while (!who.empty() && who.back() == ' ') who.pop_back();
  add(MessageKind::kFatal, who + ": " + std::string(msg, nm));
}

}  // namespace

void register_host_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    int ierr = 0;
    verreg_(hydro_logmes, hydro_bombed, hydro_faterr, &ierr);
  });
}

std::vector<HostMessage> take_host_messages() {
  std::lock_guard<std::mutex> guard(lock());
  std::vector<HostMessage> out;
  out.swap(store());
  return out;
}

MessageCapture::MessageCapture(std::vector<HostMessage>& sink) : previous_(t_sink) {
  t_sink = &sink;
}

MessageCapture::~MessageCapture() {
  t_sink = previous_;
}

void keep_host_messages(std::vector<HostMessage>& messages) {
  std::lock_guard<std::mutex> guard(lock());
  for (auto& m : messages)
    if (store().size() < 1000) store().push_back(std::move(m));
  messages.clear();
}

std::string joined(const std::vector<HostMessage>& messages, MessageKind kind) {
  std::string out;
  for (const auto& m : messages) {
    if (m.kind != kind) continue;
    if (!out.empty()) out += "; ";
    out += m.text;
  }
  return out;
}

}  // namespace ver::hydro
