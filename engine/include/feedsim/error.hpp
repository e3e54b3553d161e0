// Errors and results: the one place where failures are described (MuJoCo-style strings, no
// exception crosses a module boundary). Messages carry their place: "file:line: what".
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace feedsim {

// A failure: a human-readable message that already names the file, line or field at fault.
struct Error {
  std::string message;  // e.g. "assets/x.urdf:42: <joint name=\"elbow\">: missing <axis>"
};

// Either a value or an Error (BehaviorTree.CPP's Expected<T>); test with ok() before value() or error().
template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}                // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}            // NOLINT: implicit by design
  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  const Error& error() const { return std::get<Error>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> v_;
};

// Result of an operation with no value: success or an Error, with Result's polarity: ok() (and
// `if (status)`) is success; error() only when !ok(). `return {};` is success, `return Error{...};`
// a failure: `if (Status s = f(); !s.ok()) return s.error();` passes one on.
class Status {
 public:
  Status() = default;                                  // success
  Status(Error error) : error_(std::move(error)) {}    // NOLINT: implicit by design
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

// Builds an Error from parts: fail("file.urdf", 12, "missing <axis>") -> "file.urdf:12: missing <axis>".
Error fail(const std::string& file, int line, const std::string& what);
// Builds an Error without a line: fail("file.urdf", "no <robot> element") -> "file.urdf: no <robot> element".
Error fail(const std::string& file, const std::string& what);

// A bad field of a definition: fieldError("plate", "rim_height", "must be > 0", "-1") ->
// "plate.rim_height must be > 0 (got -1)".
Error fieldError(const std::string& prefix, const std::string& field, const std::string& rule, const std::string& got);
// One real field: finite ("must be finite"), then `ok`, else fieldError with `rule`; the value
// is shown as its shortest round-trip text.
Status checkReal(const std::string& prefix, const std::string& field, double v, bool ok, const std::string& rule);
// A real field in [lo, hi] ((lo, hi] with lo_open): checkRange("limits.linear_speed", 0.3, 0.04, 0.2) ->
// "limits.linear_speed must be in [0.04, 0.2] (got 0.3)"; NaN and infinities fail the same way.
Status checkRange(const std::string& field, double v, double lo, double hi, bool lo_open = false);

}  // namespace feedsim
