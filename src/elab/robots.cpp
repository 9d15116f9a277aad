// Pass 4: robots — bodies and the resource instances on them.
#include <fmt/format.h>

#include "elab/passes.hpp"

namespace iinv::elab {

void elaborate_robots(Context& ctx) {
  for_each_decl<ast::RobotDecl>(ctx, [&](const ast::RobotDecl& r) {
    if (!owns_its_name(ctx, r)) return;
    Robot robot{r.name.text, {}, r.name.span};
    const PassedOverWatch watch(ctx);
    for (const ast::CountedName& item : r.inventory) {
      auto id = ctx.model.resources.find(item.name.text);
      if (!id) {
        unknown_name(ctx, item.name, DeclKind::resource, "E0501");
        continue;
      }
      if (is_incomplete(ctx, item.name.text)) ctx.incomplete.insert(r.name.text);
      if (item.count == 0) {
        ctx.diags.error(item.span, "E0502", "a robot carries at least one instance of what it lists");
        continue;
      }
      robot.inventory[*id] += item.count;
    }
    // A robot with a broken resource on it serves demands elab cannot see: agents on it are not checked.
    if (watch.saw_passed_over()) ctx.incomplete.insert(r.name.text);
    ctx.model.robots.emplace(robot.name, std::move(robot));
  });
}

}  // namespace iinv::elab
