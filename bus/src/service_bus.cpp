#include "floe/bus/service_bus.hpp"

#include <unistd.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "floe/bus/curve.hpp"
#include "frame.hpp"

namespace floe::bus {

namespace v1 = floe::v1;
using std::chrono::milliseconds;

namespace {

bool poll_in(zmq::socket_t& socket, milliseconds timeout) {
  zmq::pollitem_t item{static_cast<void*>(socket), 0, ZMQ_POLLIN, 0};
  return detail::poll(&item, 1, timeout) > 0;
}

std::string unique_routing_id(Role role) {
  std::random_device device;
  std::ostringstream out;
  out << role_name(role) << '-' << ::getpid() << '-' << std::hex << device() << device();
  return out.str();
}

}  // namespace

ServiceBus::ServiceBus(zmq::context_t& context, std::string endpoint, v1::Hello hello, BusOptions options)
    : context_(context), endpoint_(std::move(endpoint)), hello_(std::move(hello)), options_(std::move(options)) {
  if (hello_.protocol_version() == 0) hello_.set_protocol_version(kProtocolVersion);
}

ServiceBus::~ServiceBus() {
  try {
    stop_keeper();
  } catch (...) {
  }
}

void ServiceBus::log(const std::string& message) const { detail::log_line(options_, message); }

v1::Accept ServiceBus::connect(milliseconds timeout) {
  if (dealer_) throw BusError("ServiceBus::connect called twice; make one ServiceBus per connection");
  dealer_ = zmq::socket_t(context_, zmq::socket_type::dealer);
  // A fixed routing id keeps this service recognisable across a DEALER reconnect.
  dealer_.set(zmq::sockopt::routing_id, unique_routing_id(hello_.role()));
  dealer_.set(zmq::sockopt::linger, 500);
  dealer_.set(zmq::sockopt::maxmsgsize, detail::hard_frame_limit(options_.max_frame_bytes));
  // With CURVE, a refused key shows only as a handshake event: watch for it, so the
  // service says why instead of waiting out its connect timeout.
  zmq::socket_t monitor;
  if (!options_.curve_key_dir.empty()) {
    const std::string address = "inproc://floe-service-monitor-" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
    if (zmq_socket_monitor(dealer_.handle(), address.c_str(),
                           ZMQ_EVENT_HANDSHAKE_FAILED_AUTH | ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL) == 0) {
      monitor = zmq::socket_t(context_, zmq::socket_type::pair);
      monitor.set(zmq::sockopt::linger, 0);
      monitor.connect(address);
    }
    if (options_.curve_server_key.empty())
      throw BusError("CURVE service without the coordinator's public key; give --curve-server-key FILE");
    const CurveKeyPair pair = read_curve_key_pair(options_.curve_key_dir);
    dealer_.set(zmq::sockopt::curve_serverkey, read_curve_public_key(options_.curve_server_key));
    dealer_.set(zmq::sockopt::curve_publickey, pair.public_key);
    dealer_.set(zmq::sockopt::curve_secretkey, pair.secret_key);
  }
  try {
    dealer_.connect(endpoint_);
  } catch (const zmq::error_t& e) {
    throw BusError("cannot connect to coordinator endpoint " + endpoint_ + ": " + e.what() +
                   "; use inproc://NAME, ipc:///PATH or tcp://HOST:PORT");
  }
  v1::Envelope envelope;
  *envelope.mutable_hello() = hello_;
  envelope.mutable_header()->set_protocol_version(kProtocolVersion);
  envelope.mutable_header()->set_seq(++out_seq_);
  dealer_.send(detail::encode(envelope), zmq::send_flags::none);

  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (monitor && left > milliseconds{0}) {
      zmq::pollitem_t items[] = {{static_cast<void*>(dealer_), 0, ZMQ_POLLIN, 0},
                                 {static_cast<void*>(monitor), 0, ZMQ_POLLIN, 0}};
      detail::poll(items, 2, std::min(left, milliseconds{100}));
      if (items[1].revents & ZMQ_POLLIN) {
        zmq::message_t event;
        (void)monitor.recv(event, zmq::recv_flags::dontwait);
        zmq_socket_monitor(dealer_.handle(), nullptr, 0);
        throw Refused("the coordinator at " + endpoint_ +
                      " refused this service at the CURVE handshake; its public key must be in the coordinator's "
                      "client_key_dir, and --curve-server-key must be the coordinator's public key");
      }
      if (!(items[0].revents & ZMQ_POLLIN)) continue;
    } else if (left <= milliseconds{0} || !poll_in(dealer_, left))
      throw Timeout("no answer from coordinator at " + endpoint_ + " within " + std::to_string(timeout.count()) +
                    " ms; check the coordinator runs and the endpoint is right");
    zmq::message_t message;
    if (!dealer_.recv(message, zmq::recv_flags::dontwait)) continue;
    v1::Envelope answer;
    std::string why;
    if (detail::check_frame(message.data(), message.size(), options_.max_frame_bytes, answer, why) !=
        v1::ERROR_CODE_UNSPECIFIED) {
      log("handshake answer dropped: " + why);
      continue;
    }
    if (answer.has_refuse()) throw Refused(answer.refuse().reason());
    if (answer.has_error())
      throw BusError("coordinator answered Hello with " + v1::ErrorCode_Name(answer.error().code()) + ": " +
                     answer.error().message());
    if (!answer.has_accept()) {
      log("unexpected " + std::string(body_name(answer)) + " during handshake dropped");
      continue;
    }
    if (detail::check_seq(answer, in_seq_, why) != v1::ERROR_CODE_UNSPECIFIED)
      throw BusError("coordinator's Accept out of order: " + why);
    const v1::Accept& accept = answer.accept();
    run_id_ = accept.run_id();
    if (accept.heartbeat_ms() > 0) options_.heartbeat_ms = accept.heartbeat_ms();
    if (accept.timeout_ms() > 0) options_.timeout_ms = accept.timeout_ms();

    if (monitor) zmq_socket_monitor(dealer_.handle(), nullptr, 0);
    last_seen_ = last_sent_ = Clock::now();
    busy_ = true;  // until serve(): the caller configures its solver while the keeper tends the link
    keeper_ = std::thread([this] { keeper_loop(); });
    return accept;
  }
}

void ServiceBus::send_frame(v1::Envelope& envelope) {
  auto* header = envelope.mutable_header();
  header->set_protocol_version(kProtocolVersion);
  header->set_run_id(run_id_);
  header->set_seq(++out_seq_);
  dealer_.send(detail::encode(envelope), zmq::send_flags::none);
  last_sent_ = Clock::now();
}

void ServiceBus::send_status(v1::Envelope& envelope) {
  envelope.mutable_header()->set_macro_step(macro_step_);
  envelope.mutable_header()->set_sim_time(sim_time_);
  send_frame(envelope);
}

void ServiceBus::send_error(v1::ErrorCode code, const std::string& why) {
  log("frame from coordinator: " + v1::ErrorCode_Name(code) + ": " + why);
  v1::Envelope error;
  error.mutable_error()->set_code(code);
  error.mutable_error()->set_message(why);
  send_status(error);
}

void ServiceBus::drain_incoming() {
  while (!shutdown_seen_) {
    zmq::message_t message;
    if (!dealer_.recv(message, zmq::recv_flags::dontwait)) return;
    while (message.more()) {  // only single-part frames are ours
      zmq::message_t extra;
      if (!dealer_.recv(extra, zmq::recv_flags::dontwait) || !extra.more()) break;
    }
    last_seen_ = Clock::now();  // any frame counts as a heartbeat
    Event event;
    std::string why;
    v1::ErrorCode code =
        detail::check_frame(message.data(), message.size(), options_.max_frame_bytes, event.envelope, why);
    if (code == v1::ERROR_CODE_UNSPECIFIED) code = detail::check_seq(event.envelope, in_seq_, why);
    if (code != v1::ERROR_CODE_UNSPECIFIED) {
      if (event.envelope.has_error())
        log("dropped bad Error frame from coordinator: " + why);
      else
        send_error(code, why);
      continue;
    }
    const v1::Envelope& envelope = event.envelope;
    macro_step_ = envelope.header().macro_step();
    sim_time_ = envelope.header().sim_time();
    switch (envelope.body_case()) {
      case v1::Envelope::kHeartbeat: break;
      case v1::Envelope::kError:
        log("coordinator reported " + v1::ErrorCode_Name(envelope.error().code()) + ": " + envelope.error().message());
        break;
      case v1::Envelope::kShutdown: {
        v1::Envelope ack;
        ack.mutable_shutdown_ack();
        send_status(ack);
        event.kind = Event::Kind::shutdown;
        event.text = envelope.shutdown().reason();
        shutdown_seen_ = true;  // nothing after Shutdown is read or answered
        queue_.push_back(std::move(event));
        return;
      }
      case v1::Envelope::kHello:
      case v1::Envelope::kAccept:
      case v1::Envelope::kRefuse:
        send_error(v1::BAD_REQUEST, std::string(body_name(envelope)) + " after the handshake; not a request");
        break;
      default: event.kind = Event::Kind::request; queue_.push_back(std::move(event));
    }
  }
}

void ServiceBus::keep_link() {
  if (shutdown_seen_ || link_down_) return;
  const auto now = Clock::now();
  if (now - last_sent_ >= milliseconds{options_.heartbeat_ms}) {
    v1::Envelope beat;
    beat.mutable_heartbeat();
    send_status(beat);
  }
  const auto silent = std::chrono::duration_cast<milliseconds>(now - last_seen_);
  if (silent > milliseconds{options_.timeout_ms}) {
    const std::string what = "coordinator at " + endpoint_ + " silent for " + std::to_string(silent.count()) +
                             " ms (timeout " + std::to_string(options_.timeout_ms) +
                             " ms); it crashed, hung or the network is down";
    log(what);
    dealer_.set(zmq::sockopt::linger, 0);  // nobody will read what is still queued
    link_lost(what, silent);
  }
}

void ServiceBus::link_lost(const std::string& what, milliseconds silent) {
  link_down_ = true;
  Event event;
  event.kind = Event::Kind::lost;
  event.text = what;
  event.silent = silent;
  queue_.push_back(std::move(event));
}

void ServiceBus::tend_socket(milliseconds wait) {
  try {
    if (wait > milliseconds{0}) {
      zmq::pollitem_t item{static_cast<void*>(dealer_), 0, ZMQ_POLLIN, 0};
      detail::poll(&item, 1, wait);
    }
    drain_incoming();
    keep_link();
  } catch (const std::exception& e) {
    link_lost(std::string("service bus failed: ") + e.what(), milliseconds{0});
  }
}

Clock::time_point ServiceBus::next_duty() const {
  return std::min(last_sent_ + milliseconds{options_.heartbeat_ms},
                  last_seen_ + milliseconds{options_.timeout_ms} + milliseconds{1});
}

void ServiceBus::keeper_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  const milliseconds heartbeat{options_.heartbeat_ms};
  // On duty, look at the socket at least this often, so a Shutdown arriving mid-handler is
  // acknowledged promptly (the old bus thread answered it at once).
  const milliseconds duty_slice = std::min(heartbeat, milliseconds{100});
  while (!stop_) {
    const bool on_duty = busy_ && !shutdown_seen_ && !link_down_;
    const auto now = Clock::now();
    keeper_wake_at_ = on_duty ? std::min(next_duty(), now + duty_slice) : now + heartbeat;
    wake_.wait_until(lock, keeper_wake_at_);
    if (!stop_ && busy_) tend_socket();
  }
}

std::string ServiceBus::serve(const Handler& handler) {
  if (!keeper_.joinable()) throw BusError("ServiceBus::serve needs a successful connect() first");
  set_busy(false);
  for (;;) {
    if (queue_.empty()) {
      tend_socket(std::clamp(
          std::chrono::duration_cast<milliseconds>(next_duty() - Clock::now()) + milliseconds{1}, milliseconds{0},
          milliseconds{options_.heartbeat_ms}));
      continue;
    }
    Event event = std::move(queue_.front());
    queue_.pop_front();
    switch (event.kind) {
      case Event::Kind::shutdown: stop_keeper(); return event.text;
      case Event::Kind::lost: stop_keeper(); throw PeerLost(v1::ROLE_UNSPECIFIED, event.silent, event.text);
      case Event::Kind::request: break;
    }
    set_busy(true);
    v1::Envelope reply = answer(handler, event.envelope);
    set_busy(false);
    // A reply after Shutdown or after the coordinator was lost has nobody to go to.
    if (shutdown_seen_ || link_down_) continue;
    try {
      send_frame(reply);
    } catch (const std::exception& e) {
      link_lost(std::string("service bus failed: ") + e.what(), milliseconds{0});
    }
  }
}

v1::Envelope ServiceBus::answer(const Handler& handler, const v1::Envelope& request) const {
  v1::Envelope reply;
  try {
    reply = handler(request);
    if (reply.body_case() == v1::Envelope::BODY_NOT_SET) {
      reply.Clear();
      reply.mutable_error()->set_code(v1::BAD_REQUEST);
      reply.mutable_error()->set_message("service has no answer to " + std::string(body_name(request)) +
                                         "; this solver does not handle that request");
    }
  } catch (const std::exception& e) {
    reply.Clear();
    reply.mutable_error()->set_code(v1::SOLVER_FAILURE);
    reply.mutable_error()->set_message(std::string(body_name(request)) + " failed: " + e.what());
    log(reply.error().message());
  }
  if (!reply.has_header() || (reply.header().macro_step() == 0 && reply.header().sim_time() == 0.0)) {
    reply.mutable_header()->set_macro_step(request.header().macro_step());
    reply.mutable_header()->set_sim_time(request.header().sim_time());
  }
  return reply;
}

void ServiceBus::set_busy(bool busy) {
  // The mutex hands the socket over (and is the memory barrier ZeroMQ asks for when a socket
  // changes threads). An idle keeper sleeps a heartbeat at a time; it is woken only when its
  // next wake-up would come after a duty falls due (a Heartbeat, or the liveness check), which
  // a request path that sent its last reply moments ago almost never needs.
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ = busy;
    wake = busy && !shutdown_seen_ && !link_down_ && next_duty() < keeper_wake_at_;
  }
  if (wake) wake_.notify_one();
}

void ServiceBus::stop_keeper() {
  if (!keeper_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  keeper_.join();
}

}  // namespace floe::bus
