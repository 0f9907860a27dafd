#include "fleet/comms/message_bus.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace fleet {
namespace {

// Bad ids are programmer errors; they throw (also in release builds) rather than corrupt.
void checkId(int id, int agents, const char* what) {
  if (id < 0 || id >= agents)
    throw std::invalid_argument(std::string("MessageBus: ") + what + " id " + std::to_string(id) +
                                " is outside 0.." + std::to_string(agents - 1));
}

}  // namespace

MessageBus::MessageBus(int agents) : agents_(agents) {
  if (agents < 0)
    throw std::invalid_argument("MessageBus: negative agent count " + std::to_string(agents));
  inboxes_.resize(static_cast<std::size_t>(agents));
}

std::shared_ptr<const MessageBody> MessageBus::broadcast(int sender, double time,
                                                         MessageBody body) {
  checkId(sender, agents_, "sender");
  auto payload = std::make_shared<const MessageBody>(std::move(body));
  pending_.push_back(Envelope{sender, time, sequence_++, payload});
  return payload;
}

void MessageBus::flush() {
  // pending_ is already in sequence order; appending keeps every inbox in that order (every
  // receiver shares the one payload)
  for (const Envelope& e : pending_)
    for (int r = 0; r < agents_; ++r)
      if (r != e.sender) inboxes_[static_cast<std::size_t>(r)].push_back(e);
  pending_.clear();
}

std::vector<Envelope> MessageBus::receive(int receiver) {
  checkId(receiver, agents_, "receiver");
  return std::exchange(inboxes_[static_cast<std::size_t>(receiver)], {});
}

}  // namespace fleet
