#pragma once
// A service's end of the bus: one ZeroMQ DEALER connected to the coordinator's endpoint.
// The service may start before or after the coordinator (the DEALER reconnects).
//
// The caller's thread owns the socket while it waits for a request, and receives, checks and
// answers frames itself, so a request reaches the handler and its reply leaves with no thread
// hop beyond ZeroMQ's own I/O thread. While the handler computes (and between connect() and
// serve()) a keeper thread takes the socket over under a mutex: it wakes when a Heartbeat or
// the liveness check falls due (and at least every 100 ms), sends Heartbeat, reads what
// arrived (queueing requests, acknowledging Shutdown at once) and checks the coordinator's
// liveness. Frames that fail the checks (too large, unparsable, wrong version, seq
// repeated or skipped, empty body) get an Error reply and are dropped (and logged); the
// bus keeps serving. Error frames from the coordinator are logged and not answered.

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "floe/bus/common.hpp"

namespace floe::bus {

class ServiceBus {
 public:
  // Handler: one reply per request. An exception escaping it becomes an Error reply with
  // code SOLVER_FAILURE and the exception text; serving continues. The reply's header
  // macro_step and sim_time are copied from the request unless the handler set a header.
  using Handler = std::function<floe::v1::Envelope(const floe::v1::Envelope& request)>;

  // hello.protocol_version is sent as given, or as kProtocolVersion when 0.
  ServiceBus(zmq::context_t& context, std::string endpoint, floe::v1::Hello hello, BusOptions options = {});
  ~ServiceBus();
  ServiceBus(const ServiceBus&) = delete;
  ServiceBus& operator=(const ServiceBus&) = delete;

  // Sends Hello and waits up to `timeout` for the answer. Returns Accept (and from then on
  // uses its heartbeat_ms/timeout_ms and run_id); throws Refused with the coordinator's
  // reason, Timeout when no answer came. Heartbeats start flowing as soon as it returns,
  // so the service may configure itself for a long time before calling serve().
  floe::v1::Accept connect(std::chrono::milliseconds timeout);

  // Serves requests until the coordinator sends Shutdown (returns its reason, after the
  // ShutdownAck went out). Throws PeerLost when the coordinator was silent for timeout_ms.
  std::string serve(const Handler& handler);

 private:
  struct Event {
    enum class Kind { request, shutdown, lost };
    Kind kind = Kind::request;
    floe::v1::Envelope envelope;
    std::string text;
    std::chrono::milliseconds silent{0};
  };
  // These run on whichever thread owns the socket (the caller when !busy_, else the keeper
  // holding mutex_); queue_ and the link state below belong to the socket's owner.
  void send_frame(floe::v1::Envelope& envelope);
  void send_status(floe::v1::Envelope& envelope);  // a frame of ours: header at the last step seen
  void send_error(floe::v1::ErrorCode code, const std::string& why);
  void drain_incoming();  // reads every waiting frame; queues requests and Shutdown
  void keep_link();       // Heartbeat when due; queues `lost` when the coordinator went silent
  void link_lost(const std::string& what, std::chrono::milliseconds silent);
  // Waits up to `wait` for a frame, then drain_incoming + keep_link; a failing socket is
  // queued as `lost`.
  void tend_socket(std::chrono::milliseconds wait = std::chrono::milliseconds{0});
  Clock::time_point next_duty() const;
  floe::v1::Envelope answer(const Handler& handler, const floe::v1::Envelope& request) const;
  void set_busy(bool busy);
  void keeper_loop();
  void stop_keeper();
  void log(const std::string& message) const;

  zmq::context_t& context_;
  std::string endpoint_;
  floe::v1::Hello hello_;
  BusOptions options_;
  std::string run_id_;
  zmq::socket_t dealer_;
  std::uint64_t out_seq_ = 0;
  std::uint64_t in_seq_ = 0;
  std::uint64_t macro_step_ = 0;  // of the last frame received, for our Heartbeat and Error headers
  double sim_time_ = 0.0;
  Clock::time_point last_seen_;
  Clock::time_point last_sent_;
  std::deque<Event> queue_;
  bool shutdown_seen_ = false;
  bool link_down_ = false;

  std::mutex mutex_;  // guards busy_ and stop_, and the socket while busy_
  std::condition_variable wake_;
  bool busy_ = false;
  bool stop_ = false;
  Clock::time_point keeper_wake_at_;  // when the keeper next looks (it sets this under mutex_)
  std::thread keeper_;
};

}  // namespace floe::bus
