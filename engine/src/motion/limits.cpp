// The arm's Cartesian limits (feedsim/limits.hpp): their stated ranges.
#include "feedsim/limits.hpp"

namespace feedsim {

Status validate(const ControlLimits& l, const std::string& p) {
  if (Status s = checkRange(p + ".linear_speed", l.linear_speed, 0.04, 0.20); !s.ok()) return s;
  if (Status s = checkRange(p + ".angular_speed", l.angular_speed, 0.0, 1.07, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".linear_accel", l.linear_accel, 0.0, 0.64, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".angular_accel", l.angular_accel, 0.0, 100.0, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".joint_limit_margin", l.joint_limit_margin, 0.0, 1.0, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".singular_stop", l.singular_stop, 0.0, 1.0, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".singular_slow", l.singular_slow, l.singular_stop, 1.0, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".contact_force_n", l.contact_force_n, 0.0, 1000.0); !s.ok()) return s;
  // Compliance rides below the force limit's within-tick stop (half of it), when there is one.
  if (Status s = checkRange(p + ".press_force_n", l.press_force_n, 0.0, l.contact_force_n > 0.0 ? 0.5 * l.contact_force_n : 1000.0);
      !s.ok())
    return s;
  if (Status s = checkRange(p + ".press_reach", l.press_reach, 0.0, 0.05); !s.ok()) return s;
  if (Status s = checkRange(p + ".press_speed", l.press_speed, 0.0, 0.05, true); !s.ok()) return s;
  if (Status s = checkRange(p + ".press_friction", l.press_friction, 0.0, 2.0); !s.ok()) return s;
  return {};
}

}  // namespace feedsim
