#include "floe/coordinator/peer.hpp"

#include <stdexcept>

#include "floe/bus/coordinator_bus.hpp"

namespace floe::coordinator {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool is_wall_clock(const std::string& name) {
  return name.size() > 7 && name.compare(name.size() - 7, 7, "_wall_s") == 0;
}

double take_wall_clock(google::protobuf::RepeatedPtrField<floe::v1::Scalar>& list) {
  double sum = 0.0;
  for (int k = list.size() - 1; k >= 0; --k)
    if (is_wall_clock(list.Get(k).name())) {
      sum += list.Get(k).value();
      list.DeleteSubrange(k, 1);
    }
  return sum;
}
}  // namespace

void Peer::take_handler_time(Envelope& reply) {
  if (reply.has_fluid_step_reply()) handler_seconds_ += take_wall_clock(*reply.mutable_fluid_step_reply()->mutable_diagnostics());
  if (reply.has_ice_step_reply()) handler_seconds_ += take_wall_clock(*reply.mutable_ice_step_reply()->mutable_diagnostics());
}

BusPeer::BusPeer(bus::CoordinatorBus& bus, bus::Role role, std::chrono::milliseconds reply_timeout)
    : bus_(bus), role_(role), reply_timeout_(reply_timeout) {}

void BusPeer::send(Envelope& request) {
  sent_at_ = std::chrono::steady_clock::now();
  bus_.send(role_, request);
}

Envelope BusPeer::receive() {
  Envelope reply = bus_.receive(role_, reply_timeout_);
  round_trip_seconds_ += seconds_since(sent_at_);
  take_handler_time(reply);
  return reply;
}

InProcessPeer::InProcessPeer(bus::Role role, Handler handler)
    : role_(role), handler_(std::move(handler)) {}

void InProcessPeer::send(Envelope& request) {
  if (has_reply_) throw std::logic_error("InProcessPeer: a request is already in flight");
  reply_ = handler_(request);
  has_reply_ = true;
}

Envelope InProcessPeer::receive() {
  if (!has_reply_) throw std::logic_error("InProcessPeer: receive without a request");
  has_reply_ = false;
  if (reply_.has_error())
    throw bus::RemoteError(role_, reply_.error().code(),
                           std::string(bus::role_name(role_)) + " service: " + reply_.error().message());
  take_handler_time(reply_);
  return std::move(reply_);
}

}  // namespace floe::coordinator
