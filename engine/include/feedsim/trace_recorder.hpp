// The trace as a run records it (the format: trace.hpp): the header, then one row per control
// tick, written to a file when one is named, and the SHA-256 of every byte, kept also when no
// file is written (Session::traceSha256, the stored trace hashes).
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "feedsim/controller.hpp"
#include "feedsim/error.hpp"
#include "feedsim/sha256.hpp"

namespace feedsim {

class TraceRecorder {
 public:
  // Starts a trace for `nq` joints plus `extra` column names: opens `path` (empty = no file) and
  // records the header. Error: "PATH: cannot write trace file".
  static Result<std::unique_ptr<TraceRecorder>> open(const std::string& path, int nq,
                                                     const std::vector<std::string>& extra = {});
  // Records one row; `extra` values follow the standard columns, in the order of the extra names.
  void write(const TraceRow& row, const std::vector<std::string>& extra = {});
  // SHA-256 of every byte recorded so far, header included (64 lowercase hex digits).
  std::string sha256() const;
  // Flushes and closes the file (nothing without one, or when already closed). Error when
  // anything failed to write: "PATH: error while writing the trace".
  Status finish();

 private:
  void record(const std::string& text);  // hashed, and written when the file is open

  std::string path_;     // "" = no file
  std::ofstream out_;
  bool failed_ = false;  // a write failed
  Sha256 hash_;
};

}  // namespace feedsim
