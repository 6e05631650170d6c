// The host's message routines for the VER hooks (MIG style: LOGMES, BOMBED, FATERR; ver_abi.h
// A8), registered once with VERREG. Messages are collected (thread-safe) and taken by the host:
// FATERR text goes into set-up errors, BOMBED text into the reason of a failed cycle.
#pragma once

#include <string>
#include <vector>

namespace ver::hydro {

enum class MessageKind { kLog, kBombed, kFatal };

struct HostMessage {
  MessageKind kind;
  std::string text;
};

/// Registers the routines with VERREG (once per process; later calls do nothing).
void register_host_messages();

/// The messages received since the last call, oldest first.
std::vector<HostMessage> take_host_messages();

/// While alive, the host messages raised on this thread go into `sink` instead of the shared
/// store (the threaded block calls keep each chunk's messages apart).
class MessageCapture {
 public:
  explicit MessageCapture(std::vector<HostMessage>& sink);
  ~MessageCapture();
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

 private:
  std::vector<HostMessage>* previous_;
};

/// Appends captured messages to the shared store, in order.
void keep_host_messages(std::vector<HostMessage>& messages);

/// The texts of `messages` of the given kind joined by "; ".
std::string joined(const std::vector<HostMessage>& messages, MessageKind kind);

}  // namespace ver::hydro
