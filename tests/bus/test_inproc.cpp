// Coordinator and services in one process over inproc://: request/reply, concurrency,
// heartbeats during a long handler, remote errors, liveness of the coordinator, tracing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <thread>

#include "floe/bus/coordinator_bus.hpp"
#include "floe/bus/service_bus.hpp"
#include "floe/bus/trace.hpp"
#include "test_support.hpp"

namespace {

using namespace floe;
using namespace std::chrono_literals;
using std::chrono::milliseconds;

bus::BusOptions quiet(std::uint32_t heartbeat_ms = 100, std::uint32_t timeout_ms = 2000) {
  bus::BusOptions options;
  options.heartbeat_ms = heartbeat_ms;
  options.timeout_ms = timeout_ms;
  options.log = [](const std::string&) {};
  return options;
}

v1::Hello hello_of(v1::Role role) {
  v1::Hello hello;
  hello.set_role(role);
  hello.set_solver_name(std::string("inproc_") + std::string(bus::role_name(role)));
  hello.set_solver_version("1.0");
  return hello;
}

// A service on its own thread; records how serve() ended.
struct ThreadService {
  ThreadService(zmq::context_t& context, const std::string& endpoint, v1::Role role,
                bus::BusOptions options = quiet())
      : thread([&context, endpoint, role, options, this] {
          bus::ServiceBus service(context, endpoint, hello_of(role), options);
          try {
            service.connect(5s);
            outcome = "shutdown: " + service.serve(bus::testing::test_peer_reply);
          } catch (const std::exception& e) {
            outcome = std::string("exception: ") + e.what();
          }
        }) {}
  ~ThreadService() {
    if (thread.joinable()) thread.join();
  }
  std::string outcome;
  std::thread thread;
};

std::string unique_inproc(const std::string& name) {
  static int counter = 0;
  return "inproc://" + name + "-" + std::to_string(++counter);
}

TEST(Inproc, HandshakeThenRequestReply) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("basic");
  bus::CoordinatorBus coordinator(context, endpoint, quiet());
  ThreadService fluid(context, endpoint, v1::FLUID);
  const auto hellos = coordinator.accept({v1::FLUID}, "hash", "case: yaml", "run-1", bus::Clock::now() + 5s);
  ASSERT_EQ(hellos.count(v1::FLUID), 1u);
  EXPECT_EQ(hellos.at(v1::FLUID).solver_name(), "inproc_fluid");
  EXPECT_EQ(hellos.at(v1::FLUID).protocol_version(), bus::kProtocolVersion);
  for (std::uint64_t step = 1; step <= 3; ++step) {
    v1::Envelope request = bus::testing::fluid_step(0.0, 100, step);
    const v1::Envelope reply = coordinator.request(v1::FLUID, request, 5s);
    ASSERT_TRUE(reply.has_ice_step_reply());
    EXPECT_EQ(reply.header().macro_step(), step);
    EXPECT_EQ(reply.header().run_id(), "run-1");
    EXPECT_EQ(reply.header().protocol_version(), bus::kProtocolVersion);
    EXPECT_TRUE(bus::testing::same_bits(reply.ice_step_reply().ice(), request.fluid_step_request().ice()));
  }
  coordinator.shutdown("done");
  fluid.thread.join();
  EXPECT_EQ(fluid.outcome, "shutdown: done");
}

TEST(Inproc, BothServicesInFlightAtOnce) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("concurrent");
  bus::CoordinatorBus coordinator(context, endpoint, quiet());
  ThreadService fluid(context, endpoint, v1::FLUID);
  ThreadService ice(context, endpoint, v1::ICE);
  coordinator.accept({v1::FLUID, v1::ICE}, "", "", "run-2", bus::Clock::now() + 5s);
  // Each takes 0.3 s; run concurrently the pair takes well under 0.6 s.
  const auto start = bus::Clock::now();
  coordinator.send(v1::FLUID, bus::testing::fluid_step(0.3, 10, 1));
  coordinator.send(v1::ICE, bus::testing::fluid_step(0.3, 20, 1));
  const v1::Envelope from_ice = coordinator.receive(v1::ICE, 5s);
  const v1::Envelope from_fluid = coordinator.receive(v1::FLUID, 5s);
  const auto elapsed = bus::Clock::now() - start;
  EXPECT_EQ(from_fluid.ice_step_reply().ice().id_size(), 10);
  EXPECT_EQ(from_ice.ice_step_reply().ice().id_size(), 20);
  EXPECT_LT(elapsed, 550ms);
  coordinator.shutdown("done");
}

TEST(Inproc, HeartbeatsFlowWhileTheHandlerComputesLongerThanTheTimeout) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("long");
  bus::CoordinatorBus coordinator(context, endpoint, quiet(50, 300));
  ThreadService fluid(context, endpoint, v1::FLUID);
  coordinator.accept({v1::FLUID}, "", "", "run-3", bus::Clock::now() + 5s);
  // The handler sleeps 0.9 s, three timeouts: heartbeats from the bus thread keep both alive.
  const v1::Envelope reply = coordinator.request(v1::FLUID, bus::testing::fluid_step(0.9, 5, 1), 5s);
  EXPECT_TRUE(reply.has_ice_step_reply());
  // And a coordinator that computes for a while but calls keep_alive() stays alive too.
  for (int i = 0; i < 10; ++i) {
    std::this_thread::sleep_for(40ms);
    coordinator.keep_alive();
  }
  EXPECT_TRUE(coordinator.request(v1::FLUID, bus::testing::fluid_step(0.0, 5, 2), 5s).has_ice_step_reply());
  coordinator.shutdown("done");
  fluid.thread.join();
  EXPECT_EQ(fluid.outcome, "shutdown: done");
}

// A timeout of only 1.125 heartbeats: a Heartbeat must leave within a heartbeat of the last
// frame even when a long handler starts just before one falls due (the keeper is woken for
// it), so no request here may end in PeerLost whatever the phase between requests.
TEST(Inproc, HeartbeatsStayOnTimeWhenALongHandlerStartsJustBeforeOneIsDue) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("phase");
  bus::CoordinatorBus coordinator(context, endpoint, quiet(400, 450));
  ThreadService fluid(context, endpoint, v1::FLUID);
  coordinator.accept({v1::FLUID}, "", "", "run-3b", bus::Clock::now() + 5s);
  std::uint64_t step = 1;
  for (auto pause : {0ms, 150ms, 300ms, 370ms, 385ms, 395ms}) {
    // The coordinator keeps its own heartbeats on time while it waits, so only the service's
    // timing is under test.
    for (const auto until = bus::Clock::now() + pause; bus::Clock::now() < until;) {
      coordinator.keep_alive();
      std::this_thread::sleep_for(5ms);
    }
    EXPECT_TRUE(coordinator.request(v1::FLUID, bus::testing::fluid_step(0.5, 5, step++), 5s).has_ice_step_reply())
        << "after a pause of " << pause.count() << " ms";
  }
  coordinator.shutdown("done");
  fluid.thread.join();
  EXPECT_EQ(fluid.outcome, "shutdown: done");
}

TEST(Inproc, ServiceErrorsRaiseRemoteErrorAndServingContinues) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("errors");
  bus::CoordinatorBus coordinator(context, endpoint, quiet());
  ThreadService ice(context, endpoint, v1::ICE);
  coordinator.accept({v1::ICE}, "", "", "run-4", bus::Clock::now() + 5s);
  v1::Envelope snapshot;
  snapshot.mutable_snapshot_request()->set_out_dir("/nonexistent");
  try {
    coordinator.request(v1::ICE, snapshot, 5s);
    FAIL() << "expected RemoteError";
  } catch (const bus::RemoteError& e) {
    EXPECT_EQ(e.role(), v1::ICE);
    EXPECT_EQ(e.code(), v1::SOLVER_FAILURE);
    EXPECT_NE(std::string(e.what()).find("/nonexistent"), std::string::npos) << e.what();
  }
  v1::Envelope unknown;
  unknown.mutable_checkpoint_save()->set_path("x");
  try {
    coordinator.request(v1::ICE, unknown, 5s);
    FAIL() << "expected RemoteError";
  } catch (const bus::RemoteError& e) {
    EXPECT_EQ(e.code(), v1::BAD_REQUEST);
  }
  EXPECT_TRUE(coordinator.request(v1::ICE, bus::testing::fluid_step(0.0, 3, 1), 5s).has_ice_step_reply());
  coordinator.shutdown("done");
}

TEST(Inproc, ReceiveTimesOutWithTimeoutWhenThePeerIsAliveButSlow) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("slow");
  bus::CoordinatorBus coordinator(context, endpoint, quiet());
  ThreadService fluid(context, endpoint, v1::FLUID);
  coordinator.accept({v1::FLUID}, "", "", "run-5", bus::Clock::now() + 5s);
  coordinator.send(v1::FLUID, bus::testing::fluid_step(0.5, 1, 1));
  EXPECT_THROW(coordinator.receive(v1::FLUID, 100ms), bus::Timeout);
  EXPECT_TRUE(coordinator.receive(v1::FLUID, 5s).has_ice_step_reply());
  coordinator.shutdown("done");
}

TEST(Inproc, AcceptTimesOutNamingTheMissingRole) {
  zmq::context_t context;
  bus::CoordinatorBus coordinator(context, unique_inproc("nobody"), quiet());
  try {
    coordinator.accept({v1::ICE}, "", "", "run-6", bus::Clock::now() + 200ms);
    FAIL() << "expected Timeout";
  } catch (const bus::Timeout& e) {
    EXPECT_NE(std::string(e.what()).find("no ice service"), std::string::npos) << e.what();
  }
}

// A raw ROUTER plays a coordinator that accepts and then falls silent (hung or killed):
// the service must leave serve() with PeerLost within its timeout, so no orphan remains.
TEST(Inproc, ServiceLeavesServeWhenTheCoordinatorFallsSilent) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("silent");
  zmq::socket_t router(context, zmq::socket_type::router);
  router.bind(endpoint);
  bus::ServiceBus service(context, endpoint, hello_of(v1::FLUID), quiet());
  std::thread coordinator([&] {
    zmq::message_t identity, payload;
    ASSERT_TRUE(router.recv(identity));
    ASSERT_TRUE(router.recv(payload));
    v1::Envelope accept;
    accept.mutable_header()->set_protocol_version(bus::kProtocolVersion);
    accept.mutable_header()->set_seq(1);
    accept.mutable_accept()->set_heartbeat_ms(50);
    accept.mutable_accept()->set_timeout_ms(400);
    router.send(identity, zmq::send_flags::sndmore);
    router.send(zmq::buffer(accept.SerializeAsString()));
  });
  service.connect(5s);
  coordinator.join();
  const auto start = bus::Clock::now();
  try {
    service.serve(bus::testing::test_peer_reply);
    FAIL() << "expected PeerLost";
  } catch (const bus::PeerLost& e) {
    const auto took = std::chrono::duration_cast<milliseconds>(bus::Clock::now() - start);
    EXPECT_EQ(e.role(), v1::ROLE_UNSPECIFIED);
    EXPECT_GE(took, 350ms);
    EXPECT_LT(took, 400ms + 50ms + 200ms);
    EXPECT_NE(std::string(e.what()).find("coordinator"), std::string::npos) << e.what();
  }
}

TEST(Inproc, HundredThousandParticlesRoundTripBitExactly) {
  zmq::context_t context;
  const std::string endpoint = unique_inproc("large");
  bus::CoordinatorBus coordinator(context, endpoint, quiet());
  ThreadService fluid(context, endpoint, v1::FLUID);
  coordinator.accept({v1::FLUID}, "", "", "run-7", bus::Clock::now() + 5s);
  v1::Envelope request = bus::testing::fluid_step(0.0, 100000, 1);
  const v1::Envelope reply = coordinator.request(v1::FLUID, request, 10s);
  EXPECT_TRUE(bus::testing::same_bits(reply.ice_step_reply().ice(), request.fluid_step_request().ice()));
  coordinator.shutdown("done");
}

TEST(Inproc, TraceRecordsEveryFrameIncludingHandshakeAndHeartbeats) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("floe_bus_" + std::to_string(::getpid()) + "_run.trace")).string();
  {
    zmq::context_t context;
    bus::TraceWriter trace(path);
    bus::BusOptions options = quiet(50, 2000);
    options.trace = &trace;
    const std::string endpoint = unique_inproc("trace");
    bus::CoordinatorBus coordinator(context, endpoint, options);
    ThreadService fluid(context, endpoint, v1::FLUID);
    coordinator.accept({v1::FLUID}, "", "", "run-8", bus::Clock::now() + 5s);
    for (std::uint64_t step = 1; step <= 3; ++step)
      coordinator.request(v1::FLUID, bus::testing::fluid_step(0.12, 50, step), 5s);
    coordinator.shutdown("done");
  }
  bus::TraceReader reader(path);
  bus::TraceRecord record;
  std::vector<std::string> types;
  std::uint64_t last_out_seq = 0;
  std::uint64_t last_in_seq = 0;
  int heartbeats = 0;
  while (reader.next(record)) {
    v1::Envelope envelope;
    ASSERT_TRUE(envelope.ParseFromString(record.frame));
    EXPECT_EQ(record.seq, envelope.header().seq());
    // Every frame of the conversation is there: the seq of each direction has no gaps.
    auto& last = record.direction == bus::Direction::out ? last_out_seq : last_in_seq;
    EXPECT_EQ(record.seq, last + 1) << bus::body_name(envelope);
    last = record.seq;
    if (envelope.has_heartbeat()) ++heartbeats;
    else types.emplace_back(bus::body_name(envelope));
  }
  EXPECT_TRUE(reader.clean()) << reader.stop_message();
  EXPECT_GT(heartbeats, 0);
  const std::vector<std::string> expected = {"hello",           "accept",          "fluid_step_request", "ice_step_reply",
                                             "fluid_step_request", "ice_step_reply", "fluid_step_request", "ice_step_reply",
                                             "shutdown",        "shutdown_ack"};
  EXPECT_EQ(types, expected);
  std::ostringstream info;
  EXPECT_EQ(bus::trace_info(path, info), 0);
  EXPECT_NE(info.str().find("fluid in"), std::string::npos) << info.str();
  std::filesystem::remove(path);
}

}  // namespace
