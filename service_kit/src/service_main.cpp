#include <csignal>
#include <cstring>
#include <iostream>
#include <limits>

#include <zmq.hpp>

#include "floe/bus/service_bus.hpp"
#include "floe/config/section.hpp"
#include "floe/service_kit/service_kit.hpp"
#include "floe/service_kit/thread_tuner.hpp"
#include "floe/build_version.hpp"

namespace floe::service_kit {

namespace {

void print_usage(const ServiceDescription& s, std::ostream& out) {
  out << "usage: " << s.program << " --connect URL" << (s.models.empty() ? "" : " [--model NAME]")
      << " [--timeout-ms N] [--heartbeat-ms N]\n"
      << "       --timeout-ms: how long to wait for the coordinator (30000; 0: until it is there)\n"
      << "       [--curve-server-key FILE --curve-key-dir DIR]   (CURVE: the coordinator's public key, this service's pair)\n"
      << "       " << s.program << " --help | --version\n";
  if (!s.models.empty()) {
    out << "  models:";
    for (const auto& m : s.models) out << " " << m;
    out << (s.models.front() == "case" ? "   (case: the model the case file's section names)" : "") << "\n";
  }
}

int usage(const ServiceDescription& s, const std::string& what) {
  std::cerr << s.program << ": " << what << "\n";
  print_usage(s, std::cerr);
  return 2;
}

}  // namespace

int service_main(int argc, char** argv, const ServiceDescription& s) {
  std::string endpoint, model = s.models.empty() ? "" : s.models.front();
  bus::BusOptions options;
  long connect_ms = 30000;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&](const char* what) -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(a + " needs " + what);
      return argv[++k];
    };
    try {
      if (a == "--connect") {
        endpoint = value("the coordinator's URL (ipc://..., tcp://host:port)");
      } else if (a == "--model" && !s.models.empty()) {
        model = value("a model name");
        if (std::find(s.models.begin(), s.models.end(), model) == s.models.end()) {
          const std::string near = config::did_you_mean(model, s.models);
          return usage(s, "unknown model '" + model + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        }
      } else if (a == "--curve-server-key") {
        options.curve_server_key = value("the coordinator's public key file");
      } else if (a == "--curve-key-dir") {
        options.curve_key_dir = value("this service's key pair folder (floecoupler keygen DIR)");
      } else if (a == "--timeout-ms") {
        connect_ms = std::stol(value("milliseconds"));
        if (connect_ms < 0) throw std::invalid_argument("--timeout-ms needs 0 (wait until the coordinator is there) or more");
        if (connect_ms == 0) connect_ms = std::numeric_limits<std::int32_t>::max();  // 24 days
      } else if (a == "--heartbeat-ms") {
        const long ms = std::stol(value("milliseconds"));
        if (ms < 10) throw std::invalid_argument("--heartbeat-ms needs at least 10");
        options.heartbeat_ms = static_cast<std::uint32_t>(ms);
      } else if (a == "--help" || a == "-h") {
        std::cout << s.program << ": a floecoupler solver service\n";
        print_usage(s, std::cout);
        return 0;
      } else if (a == "--version") {
        std::cout << s.program << " " << floe::build_version() << " (protocol v" << bus::kProtocolVersion << ")\n";
        return 0;
      } else {
        return usage(s, "unknown argument '" + a + "'");
      }
    } catch (const std::invalid_argument& e) {
      return usage(s, e.what());
    }
  }
  if (endpoint.empty()) return usage(s, "--connect URL is required");
  try {
    adaptive_threads_from_env();
  } catch (const std::invalid_argument& e) {
    std::cerr << s.program << ": " << e.what() << "\n";
    return 2;
  }
  if (options.curve_server_key.empty() != options.curve_key_dir.empty())
    return usage(s, "CURVE needs both --curve-server-key FILE and --curve-key-dir DIR");
  std::signal(SIGPIPE, SIG_IGN);
  zmq::context_t context(1);
  try {
    bus::ServiceBus link(context, endpoint, s.hello(model), options);
    const floe::v1::Accept accept = link.connect(std::chrono::milliseconds(connect_ms));
    Handler handler;
    try {
      handler = s.make(accept.case_yaml(), "case of run " + accept.run_id(), model);
    } catch (const config::CaseError& e) {
      std::cerr << s.program << ": " << e.what() << "\n";
      return 2;
    }
    const std::string reason = link.serve(handler);
    return 0;
  } catch (const bus::Refused& e) {
    std::cerr << s.program << ": refused by the coordinator: " << e.what() << "\n";
    return 3;
  } catch (const bus::PeerLost& e) {
    std::cerr << s.program << ": coordinator lost (" << e.what() << "); exiting\n";
    return 3;
  } catch (const bus::BusError& e) {
    std::cerr << s.program << ": " << e.what() << "\n";
    return 3;
  }
}

}  // namespace floe::service_kit
