#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "floe/config/section.hpp"
#include "floe/service_kit/service_kit.hpp"
#include "floe/service_kit/thread_tuner.hpp"

namespace floe::service_kit {

namespace {

Envelope error_reply(floe::v1::ErrorCode code, const std::string& message) {
  Envelope e;
  e.mutable_error()->set_code(code);
  e.mutable_error()->set_message(message);
  return e;
}

void add_wall_time(Envelope& reply, double seconds) {
  floe::v1::Scalar* s = nullptr;
  if (reply.has_fluid_step_reply()) s = reply.mutable_fluid_step_reply()->add_diagnostics();
  if (reply.has_ice_step_reply()) s = reply.mutable_ice_step_reply()->add_diagnostics();
  if (s) {
    s->set_name("handler_wall_s");
    s->set_value(seconds);
  }
}

std::uint64_t save_atomically(const SolverAdapter& a, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write checkpoint " + tmp);
    a.save(out);
    out.flush();
    if (!out) throw std::runtime_error("cannot write checkpoint " + tmp);
  }
  std::filesystem::rename(tmp, path);
  return std::filesystem::file_size(path);
}

// A ThreadTuner picks the thread count per step unless FLOE_THREADS=fixed. The mains check the
// variable first (a bad value is bad input there); here a bad value keeps OpenMP's own count.
std::shared_ptr<ThreadTuner> thread_tuner() {
  try {
    if (!adaptive_threads_from_env()) return nullptr;
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
  return std::make_shared<ThreadTuner>(omp_get_max_threads());
}

}  // namespace

Handler make_handler(std::shared_ptr<SolverAdapter> adapter, const std::string& role_name) {
  return [adapter, role_name, tuner = thread_tuner()](const Envelope& req) -> Envelope {
    const auto t0 = std::chrono::steady_clock::now();
    Envelope reply;
    *reply.mutable_header() = req.header();
    try {
      switch (req.body_case()) {
        case Envelope::kFluidStepRequest:
        case Envelope::kIceStepRequest:
          if (tuner) omp_set_num_threads(tuner->threads());
          adapter->step(req, reply);
          if (tuner) tuner->record(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          break;
        case Envelope::kSnapshotRequest:
          reply.mutable_snapshot_reply()->set_path(
              adapter->snapshot(req.snapshot_request().out_dir(), req.snapshot_request().index()));
          break;
        case Envelope::kCheckpointSave: {
          const std::string& path = req.checkpoint_save().path();
          reply.mutable_checkpoint_saved()->set_bytes(save_atomically(*adapter, path));
          reply.mutable_checkpoint_saved()->set_path(path);
          break;
        }
        case Envelope::kCheckpointRestore: {
          std::ifstream in(req.checkpoint_restore().path(), std::ios::binary);
          if (!in) return error_reply(floe::v1::BAD_REQUEST, "cannot read checkpoint " + req.checkpoint_restore().path());
          adapter->restore(in);
          reply.mutable_checkpoint_restored()->set_macro_step(req.header().macro_step());
          reply.mutable_checkpoint_restored()->set_sim_time(req.header().sim_time());
          break;
        }
        default:
          return error_reply(floe::v1::BAD_REQUEST, role_name + " service cannot handle a request of type " +
                                                        std::to_string(static_cast<int>(req.body_case())));
      }
    } catch (const NumericalFailure& e) {
      try {
        adapter->write_last_snapshot();
      } catch (...) {
      }
      return error_reply(floe::v1::NUMERICAL_FAILURE, e.what());
    } catch (const config::CaseError& e) {
      return error_reply(floe::v1::BAD_REQUEST, e.what());
    } catch (const std::exception& e) {
      return error_reply(floe::v1::SOLVER_FAILURE, e.what());
    }
    add_wall_time(reply, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return reply;
  };
}

}  // namespace floe::service_kit
