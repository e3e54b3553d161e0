#include "feedsim/error.hpp"

namespace feedsim {

Error fail(const std::string& file, int line, const std::string& what) {
  std::string m = file;
  m.append(":").append(std::to_string(line)).append(": ").append(what);
  return Error{m};
}

Error fail(const std::string& file, const std::string& what) {
  std::string m = file;
  m.append(": ").append(what);
  return Error{m};
}

}  // namespace feedsim
