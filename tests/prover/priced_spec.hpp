#pragma once
/// A spec whose minimality is proved by prices, not by counting (worked by hand where it is used).
namespace iinv::test_support {

// Two agents sense `s` (cost 3), which `p` (cost 2) and `q` (cost 1) each provide; agent b also rolls a
// wheel, so the two are separate groups. B (`one`) offers one `p` and one wheel, so one agent must buy:
// the least cost is 1, a q.
inline constexpr const char* priced_spec = R"(
resource s : sensor cost 3;
resource p : sensor cost 2 provides s;
resource q : sensor cost 1 provides s;
resource wheel : effector;
robot Rs has s, wheel;
robot Rp has p, wheel;
skill sense uses s;
skill roll uses wheel;
protocol two { agent a : Rs runs sense; agent b : Rs runs sense | roll; }
protocol one { agent c : Rp runs sense | roll; }
claim two <= one + q minimal;
)";

}  // namespace iinv::test_support
