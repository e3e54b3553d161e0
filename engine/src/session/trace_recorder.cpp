#include "feedsim/trace_recorder.hpp"

#include "feedsim/trace.hpp"

namespace feedsim {

Result<std::unique_ptr<TraceRecorder>> TraceRecorder::open(const std::string& path, int nq,
                                                           const std::vector<std::string>& extra) {
  auto r = std::unique_ptr<TraceRecorder>(new TraceRecorder());
  r->path_ = path;
  if (!path.empty()) {
    r->out_.open(path, std::ios::binary | std::ios::trunc);
    if (!r->out_) return fail(path, "cannot write trace file");
  }
  r->record(traceHeader(nq, extra));
  return r;
}

void TraceRecorder::write(const TraceRow& row, const std::vector<std::string>& extra) { record(traceLine(row, extra)); }

void TraceRecorder::record(const std::string& text) {
  hash_.update(text);
  if (!out_.is_open()) return;
  out_ << text;
  failed_ = failed_ || !out_;
}

std::string TraceRecorder::sha256() const {
  Sha256 copy = hash_;  // hexDigest() finalises: the running hash goes on
  return copy.hexDigest();
}

Status TraceRecorder::finish() {
  if (!out_.is_open()) return {};
  out_.flush();
  const bool ok = static_cast<bool>(out_) && !failed_;
  out_.close();
  if (!ok) return fail(path_, "error while writing the trace");
  return {};
}

}  // namespace feedsim
