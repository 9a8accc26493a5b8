// Replays the fuzz corpus tests/fuzz_corpus/<target>/ (and the built-in seeds) through the
// same entry functions the libFuzzer targets call, so CI (g++, no libFuzzer) keeps every
// input the fuzzers found interesting from crashing or hanging again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_entries.hpp"

namespace fs = std::filesystem;

namespace {

struct Replayed {
  int seeds = 0;
  int saved = 0;  // files of tests/fuzz_corpus/<target>/ (the fuzzers' finds and the seeds written there)
};

Replayed replay(const std::string& target, int (*entry)(const std::uint8_t*, std::size_t)) {
  Replayed r;
  for (const auto& s : floe::fuzz::seeds(target)) {
    entry(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    ++r.seeds;
  }
  const fs::path dir = fs::path(FLOE_FUZZ_CORPUS) / target;
  if (!fs::is_directory(dir)) {
    ADD_FAILURE() << "no corpus folder " << dir << ": the saved fuzz inputs are part of the repository";
    return r;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    SCOPED_TRACE(e.path().string());
    entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++r.saved;
  }
  return r;
}

// The floors are well below the committed corpus (200, 200 and 31 files) and well above the
// built-in seeds, so a lost or emptied folder fails while a fuzzer's merge that prunes it does not.
void expect_corpus(const std::string& target, int (*entry)(const std::uint8_t*, std::size_t), int floor) {
  const Replayed r = replay(target, entry);
  EXPECT_GT(r.seeds, 0) << target << ": no built-in seeds";
  EXPECT_GE(r.saved, floor) << target << ": " << r.saved << " saved inputs in tests/fuzz_corpus/" << target
                            << ", expected at least " << floor;
  EXPECT_GT(r.saved, r.seeds) << target << ": the corpus holds no more than the built-in seeds";
}

}  // namespace

TEST(FuzzCorpus, Frame) { expect_corpus("frame", floe::fuzz::frame, 100); }
TEST(FuzzCorpus, Handshake) { expect_corpus("handshake", floe::fuzz::handshake, 100); }
TEST(FuzzCorpus, Trace) { expect_corpus("trace", floe::fuzz::trace, 20); }
