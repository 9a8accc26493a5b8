#pragma once
// A solver as the coordinator sees it: requests go in, replies come out. The same schedule
// drives a service over the bus (BusPeer) or a handler inside this process (InProcessPeer);
// both pass the very same protobuf messages, so the two runs give the same bits.
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "floe/bus/common.hpp"
#include "floe/v1/floe.pb.h"

namespace floe::bus {
class CoordinatorBus;
}

namespace floe::coordinator {

using Envelope = floe::v1::Envelope;
using Handler = std::function<Envelope(const Envelope&)>;

class Peer {
 public:
  virtual ~Peer() = default;
  virtual bus::Role role() const = 0;
  std::string name() const { return std::string(bus::role_name(role())); }

  // Sends one request (header macro_step and sim_time set by the caller).
  virtual void send(Envelope& request) = 0;
  // The reply to the oldest request in flight. Throws bus::PeerLost, bus::Timeout or
  // bus::RemoteError (an Error reply, with its code) on failure.
  virtual Envelope receive() = 0;

  Envelope request(Envelope& request) {
    send(request);
    return receive();
  }

  // Seconds spent waiting for, sending and receiving frames.
  double round_trip_seconds() const { return round_trip_seconds_; }
  // The solver's own time for every step reply received, as it reported it (the *_wall_s
  // diagnostics, which receive() removes so that the coupling state stays deterministic).
  double handler_seconds() const { return handler_seconds_; }

 protected:
  // Called by receive() on every reply.
  void take_handler_time(Envelope& reply);
  double round_trip_seconds_ = 0.0;
  double handler_seconds_ = 0.0;
};

class BusPeer final : public Peer {
 public:
  BusPeer(bus::CoordinatorBus& bus, bus::Role role, std::chrono::milliseconds reply_timeout);
  bus::Role role() const override { return role_; }
  void send(Envelope& request) override;
  Envelope receive() override;

 private:
  bus::CoordinatorBus& bus_;
  bus::Role role_;
  std::chrono::milliseconds reply_timeout_;
  std::chrono::steady_clock::time_point sent_at_{};
};

class InProcessPeer final : public Peer {
 public:
  InProcessPeer(bus::Role role, Handler handler);
  bus::Role role() const override { return role_; }
  void send(Envelope& request) override;
  Envelope receive() override;

 private:
  bus::Role role_;
  Handler handler_;
  bool has_reply_ = false;
  Envelope reply_;
};

}  // namespace floe::coordinator
