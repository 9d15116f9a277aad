// TeamPricer::improve, the repair of rounded covers: it moves agents to covers the team already supplies,
// keeps the assignment's shape, and returns the additions' cost of the assignment it leaves. The costs
// are by hand from the catalogue's prices.
#include <gtest/gtest.h>

#include "design/team_pricer.hpp"
#include "design/team_problem.hpp"
#include "driver/check.hpp"

namespace iinv {
namespace {

// Every look needs the motor and an eye; a cam serves as an eye too, so each agent has two covers,
// {motor, eye} and {motor, cam}. E brings motor and eye, C brings motor and cam, M a motor alone; an added
// eye costs 3 and an added cam 4 (motors are not sold).
constexpr const char* substitutes = R"(resource motor : effector;
resource eye : sensor;
resource cam : sensor provides eye;
robot Any has motor, eye;
robot E has motor, eye;
robot C has motor, cam;
robot M has motor;
skill look uses motor, eye;
protocol task { agent a[3] : Any runs look; }
catalogue lab {
  robot E cost 5;
  robot C cost 5;
  robot M cost 2;
  resource eye cost 3;
  resource cam cost 4;
}
)";

struct Lab {
  driver::CheckedProgram program;
  std::optional<design::TeamProblem> problem;
  std::size_t group = 0, eye_cover = 0, cam_cover = 0;
};

Lab load() {
  Lab lab{driver::load_text("pricer.iinv", substitutes), {}};
  EXPECT_FALSE(lab.program.input_errors());
  auto made = design::make_team_problem(lab.program.model, lab.program.model.catalogues.at("lab"),
                                        *lab.program.model.side("task"), {});
  lab.problem = std::move(made.problem);
  const calc::ResourceId eye = *lab.program.model.resources.find("eye");
  const calc::ResourceId cam = *lab.program.model.resources.find("cam");
  const calc::DemandGroup& g = lab.problem->base.groups.at(0);
  EXPECT_EQ(lab.problem->base.groups.size(), 1u);  // the three agents are one group
  EXPECT_EQ(g.count, 3u);
  for (std::size_t c = 0; c < g.covers.size(); ++c) {
    if (g.covers[c].count(eye)) lab.eye_cover = c;
    if (g.covers[c].count(cam)) lab.cam_cover = c;
  }
  EXPECT_NE(lab.eye_cover, lab.cam_cover);
  return lab;
}

// The team of the given robots' counts.
design::Team team_of(const design::TeamProblem& p, const std::vector<std::pair<std::string, std::uint64_t>>& counts) {
  design::Team t(p.types.size(), 0);
  for (const auto& [robot, n] : counts) {
    std::size_t r = 0;
    while (r < p.types.size() && p.types[r].robot != robot) ++r;
    EXPECT_LT(r, p.types.size()) << robot;
    if (r < p.types.size()) t[r] = n;
  }
  return t;
}

// All three agents on one cover.
calc::Assignment all_on(const Lab& lab, std::size_t cover) {
  calc::Assignment x(1, std::vector<std::uint64_t>(lab.problem->base.groups[0].covers.size(), 0));
  x[0][cover] = 3;
  return x;
}

// All three agents start on `from`; the cost before and after the descent, and the agents left on eyes.
struct Case {
  const char* why;
  std::vector<std::pair<std::string, std::uint64_t>> team;
  bool from_eyes;
  std::uint64_t before, after, on_eyes;
};

TEST(DesignPricer, ImproveMovesAgentsWhereTheyCostLessAndKeepsTheShape) {
  const Lab lab = load();
  const design::TeamPricer pricer(*lab.problem);
  const Case cases[] = {
      // Every agent on the eye cover: two eyes are missing (the E's covers one), 2 x 3 = 6. Two agents
      // move to the cams the Cs bring and nothing is added.
      {"two C and one E", {{"C", 2}, {"E", 1}}, true, 6, 0, 1},
      // On the cam cover: two cams added, 8. An agent on the C's cam and two added eyes is the least, 6
      // (over the splits by agents on eyes: 0 eyes 8, 1 eye 3 + 4 = 7, 2 eyes 6, 3 eyes 9); the descent
      // takes the steps 8, 7, 6 and stops.
      {"one C and two M", {{"C", 1}, {"M", 2}}, false, 8, 6, 2},
  };
  for (const Case& c : cases) {
    const design::Team team = team_of(*lab.problem, c.team);
    calc::Assignment x = all_on(lab, c.from_eyes ? lab.eye_cover : lab.cam_cover);
    EXPECT_EQ(pricer.additions_cost(team, x), c.before) << c.why;
    EXPECT_EQ(pricer.improve(team, x), c.after) << c.why;
    EXPECT_EQ(x[0][lab.eye_cover], c.on_eyes) << c.why;
    EXPECT_TRUE(calc::assignment_shape_ok(lab.problem->base, x)) << c.why;
    EXPECT_EQ(pricer.additions_cost(team, x), c.after) << c.why;
    // At a local least nothing moves.
    EXPECT_EQ(pricer.improve(team, x), c.after) << c.why;
    EXPECT_EQ(x[0][lab.eye_cover], c.on_eyes) << c.why;
  }
}

}  // namespace
}  // namespace iinv
