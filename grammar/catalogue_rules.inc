// Rules of `catalogue` and `design` declarations (docs/language.md, "Catalogues and designs"). Textually
// included by rules_def.hpp inside namespace rules, after the claim rules whose helpers it shares; kept in
// a file of its own so the two declarations read as one piece.

IINV_CONSTRUCT(catalogue_decl_class, "the catalogue declaration");
IINV_CONSTRUCT(catalogue_robot_class, "the catalogue's robot entry");
IINV_CONSTRUCT(catalogue_part_class, "the catalogue's resource entry");
IINV_CONSTRUCT(catalogue_channel_class, "the catalogue's channel entry");
IINV_CONSTRUCT(design_decl_class, "the design declaration");
struct catalogue_name_class;
struct front_point_class;
const x3::rule<catalogue_name_class, ast::Name> catalogue_name = "a catalogue name";
const auto catalogue_name_def = prim::name;
const x3::rule<catalogue_decl_class, ast::CatalogueDecl> catalogue_decl = "a catalogue declaration";
const x3::rule<catalogue_robot_class, ast::CatalogueRobotItem> catalogue_robot = "a catalogue robot entry";
const x3::rule<catalogue_part_class, ast::CataloguePartItem> catalogue_part = "a catalogue resource entry";
const x3::rule<catalogue_channel_class, ast::CatalogueChannelItem> catalogue_channel = "a catalogue channel entry";
const x3::rule<design_decl_class, ast::DesignDecl> design_decl = "a design declaration";
const x3::rule<front_point_class, ast::FrontPointSyntax> front_point = "a front point `(COST, BITS, BODIES)`";

const auto catalogue_robot_attribute =
    (kw("cost") > prim::count[append_number(&ast::CatalogueRobotItem::cost)]) |
    (prim::kw_name("limit") > prim::count[append_number(&ast::CatalogueRobotItem::limit)]);
const auto catalogue_robot_def = annotated[kw("robot") > robot_name[assign(&ast::CatalogueRobotItem::robot)] >
                                 *catalogue_robot_attribute > ';'];
const auto catalogue_part_def = annotated[kw("resource") > resource_name[assign(&ast::CataloguePartItem::resource)] >
                                *(kw("cost") > prim::count[append_number(&ast::CataloguePartItem::cost)]) > ';'];
const auto set_broadcast = [](auto& ctx) { x3::_val(ctx).broadcast = true; };
const auto catalogue_channel_attribute =
    (kw("bits") > prim::count[append_number(&ast::CatalogueChannelItem::bits)]) |
    (kw("cost") > prim::count[append_number(&ast::CatalogueChannelItem::cost)]) |
    (prim::kw_name("limit") > prim::count[append_number(&ast::CatalogueChannelItem::limit)]);
const auto catalogue_channel_def =
    annotated[(kw("link") | kw("broadcast")[set_broadcast]) > *catalogue_channel_attribute > ';'];
const auto catalogue_entry = catalogue_robot[append(&ast::CatalogueDecl::robots)] |
                             catalogue_part[append(&ast::CatalogueDecl::parts)] |
                             catalogue_channel[append(&ast::CatalogueDecl::channels)];
const auto catalogue_decl_def = annotated[kw("catalogue") > catalogue_name[assign(&ast::CatalogueDecl::name)] > '{' >
    *recovering[catalogue_entry] >
    named(lit('}'),
          "a catalogue entry (`robot NAME cost N [limit M];`, `resource NAME cost N;`, `link bits N cost C [limit M];` "
          "or `broadcast bits N cost C [limit M];`) or '}'")];

const auto set_spanned = [](auto& ctx) { return std::make_pair(x3::_attr(ctx).value, x3::_attr(ctx).span); };
const auto set_point_cost = [](auto& ctx) { x3::_val(ctx).cost = set_spanned(ctx); };
const auto set_point_bits = [](auto& ctx) { x3::_val(ctx).bits = set_spanned(ctx); };
const auto set_point_bodies = [](auto& ctx) { x3::_val(ctx).bodies = set_spanned(ctx); };
const auto front_point_def = annotated[lit('(') > prim::count[set_point_cost] > ',' > prim::count[set_point_bits] >
                             ',' > prim::count[set_point_bodies] > ')'];

const auto design_option = (prim::kw_name("max-bodies") > prim::count[append_number(&ast::DesignDecl::max_bodies)]) |
                           (prim::kw_name("max-bits") > prim::count[append_number(&ast::DesignDecl::max_bits)]);
const auto expect_cost = [](auto& ctx) {
  x3::_val(ctx).expect = ast::DesignDecl::Expect::cost;
  x3::_val(ctx).least_cost = set_spanned(ctx);
  x3::_val(ctx).expectation_span = x3::_attr(ctx).span;
};
const auto expect_front = [](auto& ctx) {
  x3::_val(ctx).expect = ast::DesignDecl::Expect::front;
  x3::_val(ctx).expectation_span = x3::_attr(ctx).span;
};
const auto expect_none = [](auto& ctx) {
  x3::_val(ctx).expect = ast::DesignDecl::Expect::none;
  x3::_val(ctx).expectation_span = x3::_attr(ctx).span;
};
const auto push_point = [](auto& ctx) {
  x3::_val(ctx).front.push_back(x3::_attr(ctx));
  x3::_val(ctx).expectation_span.end = x3::_attr(ctx).span.end;
};
const auto design_expectation =
    named((kw("cost") > prim::count[expect_cost]) |
              (prim::kw_name("front") [expect_front] > front_point[push_point] > *(',' > front_point[push_point])) |
              prim::kw_name("none")[expect_none],
          "`cost N`, `front (COST, BITS, BODIES), ...` or `none`");
const auto design_decl_def = annotated[kw("design") > side_name[append(&ast::DesignDecl::tasks)] >
    *(',' > side_name[append(&ast::DesignDecl::tasks)]) > prim::kw_name("from") >
    catalogue_name[assign(&ast::DesignDecl::catalogue)] > *design_option > ':' > design_expectation >
    end_of<design_decl_class>];

BOOST_SPIRIT_DEFINE(catalogue_name, catalogue_decl, catalogue_robot, catalogue_part, catalogue_channel, design_decl,
                    front_point)
