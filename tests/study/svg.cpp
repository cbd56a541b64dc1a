// SPDX-License-Identifier: MIT
#include "svg.hpp"

#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "catch.hpp"
#include "pathfinder/core/atomic_file.hpp"
#include "pathfinder/core/random.hpp"
#include "xml_check.hpp"

namespace svg = pathfinder::study::svg;
using pathfinder::test::count;
using pathfinder::test::xml_error;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

// Writes `contents` to the build directory, for looking at.
void save(const std::string &name, const std::string &contents) {
    const std::filesystem::path dir{PATHFINDER_TEST_OUTPUT_DIR};
    std::filesystem::create_directories(dir);
    pathfinder::write_file_atomically(dir / name, contents);
}

// True when the text "nan" or "inf" appears anywhere (any case).
bool mentions_non_finite(const std::string &s) {
    static const std::regex non_finite{"nan|inf", std::regex::icase};
    return std::regex_search(s, non_finite);
}

void check_layout(const std::string &s); // below, with the layout checks
void check_document(const std::string &s);

// `figure` rendered, saved as `name` for looking at, and checked as every figure is.
template<typename Figure>
std::string rendered_and_checked(const std::string &name, const Figure &figure) {
    const std::string s = svg::render(figure);
    save(name, s);
    check_document(s);
    check_layout(s);
    return s;
}

// Checks the things every figure must satisfy.
void check_document(const std::string &s) {
    INFO(s.substr(0, 400));
    CHECK(xml_error(s).empty());
    CAPTURE(xml_error(s));
    CHECK(s.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "
                  "xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"",
                  0) == 0);
    CHECK(s.find("viewBox=\"0 0 ") != std::string::npos);
    CHECK(s.find(" width=\"") != std::string::npos);
    CHECK(s.find(" height=\"") != std::string::npos);
}

svg::line_chart learning_curves() {
    svg::line_chart chart;
    chart.title = "Learning curves <10x10> & friends";
    chart.x_label = "episode";
    chart.y_label = "mean return";
    for (int k = 0; k < 3; ++k) {
        svg::series s;
        s.label = "alpha = " + std::to_string(0.05 * (k + 1)).substr(0, 4);
        for (int e = 1; e <= 200; ++e) {
            const double m = -100 * std::exp(-e / (20.0 + 15 * k)) + 10 * k;
            s.x.push_back(e);
            s.y.push_back(m);
            s.low.push_back(m - 8);
            s.high.push_back(m + 8);
        }
        chart.lines.push_back(s);
    }
    return chart;
}

} // namespace

TEST_CASE("escape replaces the five XML specials and drops control characters", "[io][svg]") {
    CHECK(svg::escape("a < b & c > \"d\" 'e'") ==
          "a &lt; b &amp; c &gt; &quot;d&quot; &#39;e&#39;");
    CHECK(svg::escape("tab\tnew\nline\x01") == "tab\tnew\nline ");
    CHECK(svg::escape("Ünïcode") == "Ünïcode");
}

TEST_CASE("nice_scale picks 1-2-5 steps and grows to multiples of the step", "[io][svg][ticks]") {
    using Catch::Matchers::Approx;
    // [0, 1]: raw step 0.2 -> 0.2.
    const auto a = svg::nice_scale(0, 1);
    CHECK_THAT(a.ticks, Approx(std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1}));
    CHECK(a.low == 0);
    CHECK(a.high == 1);
    // [3, 97]: raw 18.8 -> 20; grows to [0, 100].
    const auto b = svg::nice_scale(3, 97);
    CHECK_THAT(b.ticks, Approx(std::vector<double>{0, 20, 40, 60, 80, 100}));
    // [-0.5, 0.5]: raw 0.2 -> 0.2; -0.5 / 0.2 = -2.5 -> -3.
    const auto c = svg::nice_scale(-0.5, 0.5);
    CHECK_THAT(c.ticks, Approx(std::vector<double>{-0.6, -0.4, -0.2, 0, 0.2, 0.4, 0.6}));
    // [0, 2000] (episodes): raw 400 -> 500.
    const auto d = svg::nice_scale(1, 2000);
    CHECK_THAT(d.ticks, Approx(std::vector<double>{0, 500, 1000, 1500, 2000}));
    // [0.013, 0.047]: raw 0.0068 -> 0.01.
    const auto e = svg::nice_scale(0.013, 0.047);
    CHECK_THAT(e.ticks, Approx(std::vector<double>{0.01, 0.02, 0.03, 0.04, 0.05}));
    // Exact decimal labels: 3 * 0.2 is written 0.6.
    CHECK(a.ticks[3] == 0.6);
    // Degenerate and bad ranges.
    CHECK_THAT(svg::nice_scale(0, 0).ticks, Approx(std::vector<double>{-1, -0.5, 0, 0.5, 1}));
    CHECK_THAT(svg::nice_scale(50, 50).ticks,
               Approx(std::vector<double>{44, 46, 48, 50, 52, 54, 56}));
    CHECK_THAT(svg::nice_scale(1, 0).ticks, Approx(a.ticks));
    CHECK_THAT(svg::nice_scale(not_a_number, 1).ticks, Approx(a.ticks));
}

TEST_CASE("log_scale ticks 1-2-5 values up to three decades, powers of ten beyond",
          "[io][svg][ticks]") {
    using Catch::Matchers::Approx;
    const auto a = svg::log_scale(500, 5000);
    CHECK(a.log);
    CHECK_THAT(a.ticks, Approx(std::vector<double>{500, 1000, 2000, 5000}));
    const auto b = svg::log_scale(3, 97);
    CHECK_THAT(b.ticks, Approx(std::vector<double>{2, 5, 10, 20, 50, 100}));
    const auto c = svg::log_scale(0.003, 400000);
    CHECK(c.low == Catch::Detail::Approx(0.001));
    CHECK(c.high == Catch::Detail::Approx(1e6));
    CHECK_THAT(c.ticks,
               Approx(std::vector<double>{0.001, 0.01, 0.1, 1, 10, 100, 1000, 1e4, 1e5, 1e6}));
    const auto d = svg::log_scale(1, 1e30);
    // 31 powers of ten: every third one (ceil(30 / 10) = 3).
    CHECK_THAT(d.ticks, Approx(std::vector<double>{1, 1e3, 1e6, 1e9, 1e12, 1e15, 1e18, 1e21, 1e24,
                                                   1e27, 1e30})
                            .epsilon(1e-9));
    CHECK_THAT(svg::log_scale(-1, 0).ticks, Approx(std::vector<double>{1, 2, 5, 10}));
    CHECK_THAT(svg::log_scale(100, 100).ticks, Approx(std::vector<double>{50, 100, 200}));
}

TEST_CASE("a line chart is well-formed SVG with title, labels, legend and bands",
          "[io][svg][line]") {
    const auto chart = learning_curves();
    const std::string s = svg::render(chart);
    save("line_chart.svg", s);
    check_document(s);
    CHECK(s.find("Learning curves &lt;10x10&gt; &amp; friends") != std::string::npos);
    CHECK(s.find(">episode</text>") != std::string::npos);
    CHECK(s.find(">mean return</text>") != std::string::npos);
    CHECK(count(s, "class=\"line\"") == 3);
    CHECK(count(s, "class=\"band\"") == 3);
    CHECK(s.find(">alpha = 0.05</text>") != std::string::npos);
    CHECK(s.find(svg::okabe_ito[0]) != std::string::npos);
    CHECK_FALSE(mentions_non_finite(s));
}

TEST_CASE("a line chart never writes non-finite values and breaks lines there", "[io][svg][line]") {
    svg::line_chart chart;
    chart.title = "gaps";
    chart.log_x = true;
    svg::series s;
    s.label = "with gaps";
    s.x = {0, 1, 2, 3, not_a_number, 5, 6, 7, 8, 9, -1};
    s.y = {1, 2, not_a_number, 4, 5, 6, infinity, 8, 9, 10, 11};
    s.low = {0, 1, 2, 3, 4, 5, 6, -infinity, 8, 9, 10};
    s.high = {2, 3, 4, 5, 6, 7, 8, 9, not_a_number, 11, 12};
    chart.lines.push_back(s);
    const std::string text = svg::render(chart);
    save("line_chart_gaps.svg", text);
    check_document(text);
    CHECK_FALSE(mentions_non_finite(text));
    // x = 0 and x = -1 are off a log axis; runs {1}, {3}, {5}, {7, 8, 9}: three isolated points.
    CHECK(count(text, "class=\"point\"") == 3);
}

TEST_CASE("empty line charts render a frame and a no-data note", "[io][svg][line]") {
    svg::line_chart chart;
    CHECK(svg::render(chart).find("no data") != std::string::npos);
    check_document(svg::render(chart));
    chart.lines.push_back(svg::series{"only gaps", {not_a_number, 1}, {2, not_a_number}});
    chart.lines.push_back(svg::series{"empty", {}, {}});
    const std::string s = svg::render(chart);
    check_document(s);
    CHECK(s.find("no data") != std::string::npos);
    CHECK_FALSE(mentions_non_finite(s));
    chart.width = 1;
    chart.height = -5;
    check_document(svg::render(chart));
}

TEST_CASE("line chart y_min and y_max fix the vertical axis", "[io][svg][line]") {
    auto chart = learning_curves();
    chart.y_min = -50;
    chart.y_max = 50;
    const std::string s = svg::render(chart);
    check_document(s);
    // The axis spans exactly [-50, 50]; ticks are the nice ones inside it (step 20).
    CHECK(s.find(">-40</text>") != std::string::npos);
    CHECK(s.find(">40</text>") != std::string::npos);
    CHECK(s.find(">-60</text>") == std::string::npos);
    CHECK(s.find(">-100</text>") == std::string::npos);
    chart.y_min = 0.25;
    chart.y_max.reset();
    check_document(svg::render(chart));
}

TEST_CASE("rendering is deterministic", "[io][svg]") {
    const auto chart = learning_curves();
    CHECK(svg::render(chart) == svg::render(chart));
}

TEST_CASE("pgfplots_table writes a header and whitespace-separated rows", "[io][svg][pgfplots]") {
    const std::string t = svg::pgfplots_table({"episode", "mean return", ""},
                                              {{1, 0.5, not_a_number}, {2, -1e-7, infinity}, {3}});
    CHECK(t == "episode mean_return c2\n1 0.5 nan\n2 -1e-07 inf\n3 nan nan\n");
    CHECK(svg::pgfplots_table({"x"}, {{1.0 / 3}}) == "x\n0.3333333333\n");
    CHECK(svg::pgfplots_table({}, {}) == "\n");
}

TEST_CASE("box summaries follow R type 7 and Tukey's 1.5 IQR whiskers", "[io][svg][box]") {
    // R: quantile(1:10, c(.25, .5, .75), type = 7) = 3.25 5.5 7.75.
    const auto a = svg::summarize({10, 9, 8, 7, 6, 5, 4, 3, 2, 1});
    CHECK(a.count == 10);
    CHECK(a.q1 == Approx(3.25));
    CHECK(a.median == Approx(5.5));
    CHECK(a.q3 == Approx(7.75));
    CHECK(a.low_whisker == 1);
    CHECK(a.high_whisker == 10);
    CHECK(a.mean == Approx(5.5));
    CHECK(a.outliers.empty());
    // 1..9, 100: same quartiles, IQR 4.5, fences -3.5 and 14.5: 100 is an outlier, whisker at 9.
    const auto b = svg::summarize({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
    CHECK(b.q1 == Approx(3.25));
    CHECK(b.q3 == Approx(7.75));
    CHECK(b.low_whisker == 1);
    CHECK(b.high_whisker == 9);
    CHECK(b.outliers == std::vector<double>{100});
    CHECK(b.mean == Approx(14.5));
    // Non-finite values are dropped: {2, 4}: q1 = 2 + 0.25 * 2 = 2.5.
    const auto c = svg::summarize({not_a_number, 4, infinity, 2, -infinity});
    CHECK(c.count == 2);
    CHECK(c.q1 == Approx(2.5));
    CHECK(c.median == Approx(3));
    CHECK(c.q3 == Approx(3.5));
    // R: quantile(c(1, 2, 4, 8, 16), .1, type = 7) = 1.4.
    CHECK(svg::quantile_type7({1, 2, 4, 8, 16}, 0.1) == Approx(1.4));
    const auto d = svg::summarize({});
    CHECK(d.count == 0);
    CHECK(std::isnan(d.median));
    const auto e = svg::summarize({7});
    CHECK(e.q1 == 7);
    CHECK(e.q3 == 7);
    CHECK(e.low_whisker == 7);
    CHECK(e.high_whisker == 7);
}

TEST_CASE("a box plot draws one box per non-empty group, outliers and means", "[io][svg][box]") {
    svg::box_plot plot;
    plot.title = "Steps on 10x10";
    plot.y_label = "steps";
    plot.groups.push_back({"A*", {18, 18, 18, 18}});
    plot.groups.push_back({"Q-learning <eps>", {1, 2, 3, 4, 5, 6, 7, 8, 9, 100, not_a_number}});
    plot.groups.push_back({"empty", {not_a_number}});
    const std::string s = svg::render(plot);
    save("box_plot.svg", s);
    check_document(s);
    CHECK(count(s, "class=\"quartiles\"") == 2);
    CHECK(count(s, "class=\"median\"") == 2);
    CHECK(count(s, "class=\"mean\"") == 2);
    // The axis follows the whiskers (1 to 18, with a margin: 0 to 20), so 100 lies beyond it:
    // an arrow at the top edge and its count, never a dot that sets the scale.
    CHECK(count(s, "class=\"outlier\"") == 0);
    CHECK(count(s, "class=\"off-scale\"") == 1);
    CHECK(s.find(">1 above</text>") != std::string::npos);
    CHECK(s.find(">20</text>") != std::string::npos);
    CHECK(s.find(">100</text>") == std::string::npos);
    CHECK(count(s, "class=\"group-label\"") == 3);
    CHECK(s.find(">Q-learning &lt;eps&gt;</text>") != std::string::npos);
    CHECK(s.find("no data") != std::string::npos);
    CHECK_FALSE(mentions_non_finite(s));
    CHECK(s == svg::render(plot));
    check_document(svg::render(svg::box_plot{}));
    CHECK(svg::render(svg::box_plot{}).find("no data") != std::string::npos);
}

TEST_CASE("box plot references and off-scale values: marks, counts and the key", "[io][svg][box]") {
    // Twenty runs of 40 steps, two of 1000: the axis stays near 40 (whiskers and the
    // reference 38), the two are counted above it and the mean (127.3) is named there too.
    svg::box_plot plot;
    plot.title = "steps";
    plot.reference_label = "A* optimum of the map";
    std::vector<double> v(20, 40.0);
    v.push_back(1000);
    v.push_back(1000);
    plot.groups.push_back({"map", v, 38});
    plot.groups.push_back({"other", {30, 31, 32}, 29});
    const std::string s = rendered_and_checked("box_reference.svg", plot);
    CHECK(count(s, "class=\"reference\"") == 2);
    CHECK(s.find(">A* optimum of the map</text>") != std::string::npos);
    CHECK(s.find(">2 above</text>") != std::string::npos);
    CHECK(s.find(">mean 127.3</text>") != std::string::npos);
    CHECK(s.find(">values beyond the axis (count)</text>") != std::string::npos);
    // The top tick is at most 50: the scale is the boxes', not the outliers'.
    const std::regex tick{">([0-9]+)</text>"};
    double top = 0;
    for (auto it = std::sregex_iterator(s.begin(), s.end(), tick); it != std::sregex_iterator();
         ++it) {
        top = std::max(top, std::stod((*it)[1]));
    }
    CHECK(top <= 50);
    // Panels: one key for all of them.
    svg::box_panels panels;
    panels.title = "two panels";
    panels.panels = {plot, plot};
    panels.panels[1].title = "(b) second";
    const std::string p = rendered_and_checked("box_panels.svg", panels);
    CHECK(count(p, "class=\"panel\"") == 2);
    CHECK(count(p, "class=\"legend\"") == 1);
    CHECK(count(p, "class=\"quartiles\"") == 4);
}

TEST_CASE("a heat map draws every cell, every arrow and a min/max scale", "[io][svg][heat]") {
    svg::heat_map map;
    map.title = "max_a Q";
    map.value_label = "max Q";
    map.width = 4;
    map.height = 3;
    map.values = {0, 1, 2, 3, 4, not_a_number, 6, 7, 8, 9, infinity, 11.5};
    map.arrows = {1, 1, 2, -1, 0, -1, 2, 3, 1, 1, 1, -1};
    const std::string s = svg::render(map);
    save("heat_map.svg", s);
    check_document(s);
    CHECK(count(s, "class=\"cell\"") == 12);
    CHECK(count(s, "class=\"arrow\"") == 9);
    // The colour bar spans round values around 0 .. 11.5 (step 5) and labels each of them.
    CHECK(count(s, "class=\"scale-tick\"") == 4);
    CHECK(s.find("class=\"scale-tick\">0</text>") != std::string::npos);
    CHECK(s.find("class=\"scale-tick\">15</text>") != std::string::npos);
    CHECK(s.find(">11.5</text>") == std::string::npos);
    CHECK(s.find(">max Q</text>") != std::string::npos);
    CHECK_FALSE(mentions_non_finite(s));
    CHECK(s == svg::render(map));
    // Blocked cells (NaN, infinity) share the dark colour.
    CHECK(count(s, "fill=\"#262626\"") == 3); // two cells and the legend swatch
    // Arrows of the wrong size are ignored; values of the wrong size give "no data".
    map.arrows.pop_back();
    CHECK(count(svg::render(map), "class=\"arrow\"") == 0);
    map.values.pop_back();
    const std::string bad = svg::render(map);
    check_document(bad);
    CHECK(bad.find("no data") != std::string::npos);
    CHECK(count(bad, "class=\"cell\"") == 0);
    // All blocked: cells drawn, no scale, a note.
    svg::heat_map blocked{"", 2, 1, {not_a_number, not_a_number}};
    const std::string b = svg::render(blocked);
    check_document(b);
    CHECK(count(b, "class=\"cell\"") == 2);
    CHECK(b.find("no data") != std::string::npos);
    CHECK_FALSE(mentions_non_finite(b));
    // Constant values: one colour, no division by zero.
    svg::heat_map flat{"flat", 2, 2, {5, 5, 5, 5}};
    CHECK_FALSE(mentions_non_finite(svg::render(flat)));
}

TEST_CASE("a heat map marks start and goal and greys the cells never visited, from their visit "
          "counts",
          "[io][svg][heat]") {
    // A 3 x 2 map: three cells never visited (values 0, the initial Q), one cell visited whose
    // value is still 0 too (it keeps its colour: its value was learned, not left), learned values
    // -4 .. -1 elsewhere.
    const svg::heat_map map{"heat",
                            3,
                            2,
                            {-4, -2, 0, 0, -1, 0},
                            {1, 1, 1, 1, 1, 1},
                            {},
                            24,
                            pathfinder::point{0, 0},
                            pathfinder::point{2, 1},
                            {7, 3, 0, 0, 2, 5},
                            "never visited in training"};
    const std::string s = rendered_and_checked("heat_unvisited.svg", map);
    CHECK(count(s, "class=\"cell unvisited\"") == 2);
    CHECK(count(s, "class=\"cell\"") == 4);
    // No arrow on a cell never visited: four of the six.
    CHECK(count(s, "class=\"arrow\"") == 4);
    // Grey for the two cells and the legend swatch; the scale runs to the visited goal's 0.
    CHECK(count(s, "fill=\"#cdcdcd\"") == 3);
    CHECK(s.find(">never visited in training</text>") != std::string::npos);
    CHECK(s.find("class=\"scale-tick\">-4</text>") != std::string::npos);
    CHECK(s.find("class=\"scale-tick\">0</text>") != std::string::npos);
    // The same values without counts: nothing is drawn as unvisited (values say nothing of it).
    svg::heat_map uncounted = map;
    uncounted.visits.clear();
    CHECK(count(svg::render(uncounted), "class=\"cell unvisited\"") == 0);
    // Counts of the wrong size are ignored.
    uncounted.visits = {0, 0};
    CHECK(count(svg::render(uncounted), "class=\"cell unvisited\"") == 0);
}

TEST_CASE("a map figure draws walls, hazards, terrain, offset paths and a legend",
          "[io][svg][map]") {
    pathfinder::grid g{6, 5};
    g.set_blocked(2, 0);
    g.set_blocked(3, 0);
    g.set_blocked(2, 1);
    g.set_blocked(2, 2);
    g.set_blocked(4, 4);
    g.set_hazard(3, 3);
    g.set_cost(0, 4, 3);
    g.set_cost(1, 4, 5);
    svg::map_figure figure;
    figure.title = "10x10 & paths";
    figure.map = &g;
    const std::vector<pathfinder::point> route{{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 3},
                                               {2, 3}, {3, 3}, {4, 3}, {5, 3}};
    figure.paths.push_back({"A*", route});
    figure.paths.push_back({"Q-learning \"greedy\"", route, "#123456"});
    figure.paths.push_back({"one cell", {{5, 0}}});
    figure.start = pathfinder::point{0, 0};
    figure.goal = pathfinder::point{5, 3};
    const std::string s = svg::render(figure);
    save("map_figure.svg", s);
    check_document(s);
    CHECK(count(s, "class=\"wall\"") == 4); // five wall cells; (2, 0) and (3, 0) are one run
    CHECK(count(s, "class=\"hazard\"") == 1);
    CHECK(count(s, "class=\"terrain\"") == 2);
    CHECK(count(s, "class=\"path\"") == 3);
    CHECK(count(s, "class=\"start\"") == 2); // the map and the legend
    CHECK(count(s, "class=\"goal\"") == 2);
    CHECK(s.find("stroke=\"#123456\"") != std::string::npos);
    CHECK(s.find(">Q-learning &quot;greedy&quot;</text>") != std::string::npos);
    CHECK(s.find(">terrain cost 2-5</text>") != std::string::npos);
    // Three layers, 16 px cells: shifted by (k - 1) * 3.2 px; (0, 0)'s centre is (24, 48).
    CHECK(s.find("points=\"20.8,44.8 ") != std::string::npos);
    CHECK(s.find("points=\"24,48 ") != std::string::npos);
    CHECK(s == svg::render(figure));
    CHECK_FALSE(mentions_non_finite(s));

    svg::map_figure none;
    const std::string n = svg::render(none);
    check_document(n);
    CHECK(n.find("no data") != std::string::npos);
}

TEST_CASE("crash course: a figure and the table behind it (docs/figures.md)", "[io][svg][docs]") {
    namespace svg = pathfinder::study::svg;

    svg::line_chart chart;
    chart.title = "Learning curve, 10x10";
    chart.x_label = "episode";
    chart.y_label = "mean return";
    chart.log_x = true;
    svg::series q{"Q-learning", {500, 1000, 2000, 5000}, {-40, -12, -3, -1}};
    q.low = {-55, -20, -6, -2}; // a 95 % interval, one value per x
    q.high = {-25, -4, 0, 0};
    chart.lines.push_back(q);

    const std::string picture = svg::render(chart); // a standalone SVG 1.1 document
    const std::string table = svg::pgfplots_table(
        {"episode", "mean", "low", "high"},
        {{500, -40, -55, -25}, {1000, -12, -20, -4}, {2000, -3, -6, 0}, {5000, -1, -2, 0}});
    // pathfinder::write_file_atomically("curve.svg", picture);
    // pathfinder::write_file_atomically("curve.dat", table);

    CHECK(xml_error(picture).empty());
    CHECK(picture.find(">1000</text>") != std::string::npos); // log ticks 500, 1000, 2000, 5000
    CHECK(table.rfind("episode mean low high\n500 -40 -55 -25\n", 0) == 0);
    save("crash_course.svg", picture);
}

TEST_CASE("numbers are written with '.' whatever the C locale", "[io][svg]") {
    const auto chart = learning_curves();
    const std::string in_c = svg::render(chart);
    const char *previous = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = previous != nullptr ? previous : "C";
    bool switched = false;
    for (const char *name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "de_DE"}) {
        if (std::setlocale(LC_NUMERIC, name) != nullptr) {
            switched = true;
            break;
        }
    }
    if (!switched) {
        WARN("no locale with a decimal comma is installed: only the C locale is checked");
    } else {
        const std::string in_other = svg::render(chart);
        const std::string table = svg::pgfplots_table({"x"}, {{0.5}});
        std::setlocale(LC_NUMERIC, saved.c_str());
        CHECK(in_other == in_c);
        CHECK(table == "x\n0.5\n");
    }
    std::setlocale(LC_NUMERIC, saved.c_str());
}

// ---- Layout: text measured with the font metrics stays on the canvas and never overlaps ----

namespace {

using pathfinder::test::layout_error;
using pathfinder::test::text_boxes;

// Every text box inside the canvas and no two overlapping.
void check_layout(const std::string &s) {
    const std::string error = layout_error(s, svg::text_width);
    INFO(s.substr(0, 300));
    CAPTURE(error);
    CHECK(error.empty());
}

// The longest map name and configuration label the default study produces.
const std::string long_map = "detour_20x20_04";
const std::string long_config = "expected-sarsa a=0.05 g=0.999 e0=0.5";

// A learning-curve chart as figures.cpp builds one, with `n` series of `points` points.
svg::line_chart study_curves(std::size_t n, int points, int width = 720) {
    svg::line_chart chart;
    chart.title = long_map + ": steps per episode, 5000 episodes (mean over seeds, 95 % interval)";
    chart.x_label = "episode";
    chart.y_label = "steps";
    chart.width = width;
    chart.x_end = 5000;
    chart.references.push_back({"A* optimum (114 steps)", 114});
    for (std::size_t k = 0; k < n; ++k) {
        svg::series s;
        s.label = long_config + " #" + std::to_string(k);
        for (int i = 0; i < points; ++i) {
            const double x = 25 + 50.0 * i;
            const double m = 114 + 800 * std::exp(-x / (60.0 + 20 * static_cast<double>(k)));
            s.x.push_back(x);
            s.y.push_back(m);
            s.low.push_back(m - 20);
            s.high.push_back(m + 20);
        }
        if (k % 2 == 1) { s.stopped_at = s.x.back(); }
        chart.lines.push_back(s);
    }
    return chart;
}

// A box plot of A* and a learner on every map of the default study (33 maps).
svg::box_plot study_boxes(int width) {
    svg::box_plot plot;
    plot.title = "Greedy path length per map: A* and the learned policies (successful runs)";
    plot.y_label = "steps";
    plot.width = width;
    for (const char *family : {"random", "detour"}) {
        for (const char *size : {"10x10", "15x15", "20x20"}) {
            for (int i = 0; i < 5; ++i) {
                const std::string map = std::string{family} + "_" + size + "_0" + std::to_string(i);
                plot.groups.push_back({"A* " + map, {40}});
                plot.groups.push_back({"q-learning " + map, {40, 41, 44, 48, 60}});
            }
        }
    }
    for (const char *size : {"10x10", "15x15", "20x20"}) {
        plot.groups.push_back({std::string{"A* study_"} + size, {30}});
        plot.groups.push_back({std::string{"q-learning study_"} + size, {30, 32}});
    }
    return plot;
}

} // namespace

TEST_CASE("text_width sums DejaVu Sans advance widths", "[io][svg][layout]") {
    // DejaVu Sans 2.37 (hmtx, 2048 units an em): 'M' 1767, 'i' 569, space 651, '0' 1303; bold 'M'
    // 2038.
    CHECK(svg::text_width("M", 2048) == Approx(1767));
    CHECK(svg::text_width("Mi 0", 2048) == Approx(1767 + 569 + 651 + 1303));
    CHECK(svg::text_width("M", 2048, true) == Approx(2038));
    CHECK(svg::text_width("", 12) == 0);
    // At 12 px "episode" is 12 / 2048 * (e 1260 + p 1300 + i 569 + s 1067 + o 1253 + d 1300 + e
    // 1260).
    CHECK(svg::text_width("episode", 12) ==
          Approx(12.0 / 2048 * (1260 + 1300 + 569 + 1067 + 1253 + 1300 + 1260)));
    // A code point beyond ASCII counts one em, however many bytes it takes.
    CHECK(svg::text_width("\xC3\xA9", 10) == Approx(10));
    CHECK(svg::text_width("\xE2\x80\x94x", 10) == Approx(10 + 10.0 * 1212 / 2048));
}

namespace {

// Big-endian reads from a font file.
std::uint32_t be(const std::string &f, std::size_t at, int bytes) {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) {
        v = v << 8 | static_cast<unsigned char>(f.at(at + static_cast<std::size_t>(i)));
    }
    return v;
}

// Advance widths (font units) of U+0020..U+007E and units per em, read from a TrueType file's
// head, hhea, hmtx and cmap (format 4) tables; empty when the file is missing.
std::vector<double> ttf_ascii_advances(const std::string &path, double &units_per_em) {
    std::ifstream in{path, std::ios::binary};
    if (!in) { return {}; }
    const std::string f{std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{}};
    std::size_t head = 0, hhea = 0, hmtx = 0, cmap = 0;
    for (std::uint32_t t = 0; t < be(f, 4, 2); ++t) {
        const std::string tag = f.substr(12 + 16 * t, 4);
        const std::size_t offset = be(f, 12 + 16 * t + 8, 4);
        if (tag == "head") { head = offset; }
        if (tag == "hhea") { hhea = offset; }
        if (tag == "hmtx") { hmtx = offset; }
        if (tag == "cmap") { cmap = offset; }
    }
    units_per_em = be(f, head + 18, 2);
    const std::uint32_t metrics = be(f, hhea + 34, 2);
    std::size_t table = 0;
    for (std::uint32_t k = 0; k < be(f, cmap + 2, 2); ++k) {
        if (be(f, cmap + 4 + 8 * k, 2) == 3 && be(f, cmap + 6 + 8 * k, 2) == 1) {
            table = cmap + be(f, cmap + 8 + 8 * k, 4);
        }
    }
    const std::uint32_t segments = be(f, table + 6, 2) / 2;
    std::vector<double> out;
    for (std::uint32_t c = 0x20; c < 0x7F; ++c) {
        std::uint32_t glyph = 0;
        for (std::uint32_t s = 0; s < segments; ++s) {
            const std::size_t ends = table + 14, starts = ends + 2 * segments + 2,
                              deltas = starts + 2 * segments, ranges = deltas + 2 * segments;
            if (c > be(f, ends + 2 * s, 2) || c < be(f, starts + 2 * s, 2)) { continue; }
            const std::uint32_t delta = be(f, deltas + 2 * s, 2), range = be(f, ranges + 2 * s, 2);
            glyph = range == 0
                        ? (c + delta) & 0xFFFF
                        : (be(f, ranges + 2 * s + range + 2 * (c - be(f, starts + 2 * s, 2)), 2) +
                           delta) &
                              0xFFFF;
            break;
        }
        out.push_back(be(f, hmtx + 4 * std::min(glyph, metrics - 1), 2));
    }
    return out;
}

} // namespace

TEST_CASE("text_width agrees with the installed DejaVu Sans files", "[io][svg][layout]") {
    // Independent oracle: the fonts' own tables, where Debian's fonts-dejavu-core put them.
    for (const bool bold : {false, true}) {
        double units = 0;
        const std::string path = std::string{"/usr/share/fonts/truetype/dejavu/DejaVuSans"} +
                                 (bold ? "-Bold" : "") + ".ttf";
        const auto advances = ttf_ascii_advances(path, units);
        if (advances.empty()) {
            WARN(path + " is not installed: the width table is not compared with the font");
            continue;
        }
        REQUIRE(advances.size() == 95);
        for (char c = 0x20; c < 0x7F; ++c) {
            CAPTURE(c, bold);
            CHECK(svg::text_width(std::string(1, c), units, bold) ==
                  Approx(advances[static_cast<std::size_t>(c - 0x20)]));
        }
    }
}

TEST_CASE("fit_text and wrap_text keep text within a width", "[io][svg][layout]") {
    const std::string long_text =
        "Convergence, cost rewards, 5000 episodes: greedy success per map size";
    CHECK(svg::fit_text("short", 12, 500) == "short");
    const std::string cut = svg::fit_text(long_text, 12, 120);
    CHECK(svg::text_width(cut, 12) <= 120);
    CHECK(cut.size() > 3);
    CHECK(cut.substr(cut.size() - 3) == "...");
    CHECK(long_text.rfind(cut.substr(0, cut.size() - 3), 0) == 0);
    CHECK(svg::fit_text("abc", 12, 1).empty());
    // A cut never splits a UTF-8 sequence: "é" is two bytes.
    const std::string accents = svg::fit_text("\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9", 10, 40);
    CHECK(accents == "\xC3\xA9\xC3\xA9\xC3\xA9..."); // 3 em + "..." (0.95 em) <= 4 em
    const auto lines = svg::wrap_text(long_text, 16, 300, 5, true);
    REQUIRE(lines.size() >= 2);
    std::string joined;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        CHECK(svg::text_width(lines[i], 16, true) <= 300);
        joined += (joined.empty() ? "" : " ") + lines[i];
        // Greedy: the next line's first word would not have fitted on this one.
        if (i + 1 < lines.size()) {
            const std::string next_word = lines[i + 1].substr(0, lines[i + 1].find(' '));
            CHECK(svg::text_width(lines[i] + " " + next_word, 16, true) > 300);
        }
    }
    CHECK(joined == long_text);
    const auto one = svg::wrap_text(long_text, 16, 300, 1, true);
    REQUIRE(one.size() == 1);
    CHECK(one[0].substr(one[0].size() - 3) == "...");
    CHECK(svg::wrap_text("", 12, 100, 2).empty());
}

TEST_CASE("the layout checker sees overlaps, rotation and the canvas edge", "[io][svg][layout]") {
    // The oracle is tested too: hand-placed texts, boxes from the metrics by hand.
    const std::string head = "<svg width=\"200\" height=\"100\">";
    const auto width = [](std::string_view t, double size, bool) {
        return static_cast<double>(t.size()) * size;
    };
    CHECK(layout_error(head + "<text x=\"10\" y=\"20\" font-size=\"10\">abc</text></svg>", width)
              .empty());
    // "abc" at 10 px: [10, 40] x [12.4, 22.4]; a second text at x = 39 overlaps by 1 px.
    CHECK_FALSE(
        layout_error(
            head + "<text x=\"10\" y=\"20\" font-size=\"10\">abc</text><text x=\"39\" y=\"20\" "
                   "font-size=\"10\">d</text></svg>",
            width)
            .empty());
    CHECK(layout_error(
              head + "<text x=\"10\" y=\"20\" font-size=\"10\">abc</text><text x=\"40\" y=\"20\" "
                     "font-size=\"10\">d</text></svg>",
              width)
              .empty());
    // Inherited size and anchor: "abcd" at 20 px centred on 190 reaches 230 > 200.
    CHECK_FALSE(layout_error(head + "<g font-size=\"20\" text-anchor=\"middle\"><text x=\"190\" "
                                    "y=\"50\">abcd</text></g></svg>",
                             width)
                    .empty());
    // Rotated -90 about (20, 90), anchor end: x in [20 - 7.6, 20 + 2.4], y in [90, 90 + 50].
    const auto boxes =
        text_boxes(head + "<text x=\"0\" y=\"0\" font-size=\"10\" text-anchor=\"end\" "
                          "transform=\"translate(20 90) rotate(-90)\">abcde</text></svg>",
                   width);
    REQUIRE(boxes.size() == 1);
    CHECK(boxes[0].left == Approx(12.4));
    CHECK(boxes[0].right == Approx(22.4));
    CHECK(boxes[0].top == Approx(90));
    CHECK(boxes[0].bottom == Approx(140));
    CHECK(text_boxes("<svg><text x=\"1\" y=\"2\">a &amp; b&#39;</text></svg>", width)[0].text ==
          "a & b'");
}

TEST_CASE("every study figure keeps its text on the canvas without overlaps", "[io][svg][layout]") {
    // Eight configurations with the longest labels: drawn as two panels of four.
    check_layout(svg::render(study_curves(8, 9)));
    check_layout(svg::render(study_curves(8, 100)));
    check_layout(svg::render(study_curves(3, 100, 480)));
    check_layout(svg::render(study_curves(1, 1, 240)));
    // Success against the budget: one series a map of the default study, Wilson intervals.
    svg::line_chart success;
    success.title = "Greedy success rate against the training budget (all configurations)";
    success.x_label = "episodes (budget)";
    success.y_label = "success (%)";
    success.log_x = true;
    success.y_min = 0.0;
    success.y_max = 100.0;
    for (int m = 0; m < 33; ++m) {
        svg::series s{long_map + " q-learning",
                      {500, 1000, 2000, 5000},
                      {7, 25, 56, 93},
                      {3, 18, 48, 88},
                      {12, 33, 63, 96}};
        success.lines.push_back(s);
    }
    const std::string success_svg = svg::render(success);
    save("layout_success.svg", success_svg);
    check_layout(success_svg);
    const std::string box720 = svg::render(study_boxes(720));
    save("layout_box_720.svg", box720);
    check_layout(box720);
    check_layout(svg::render(study_boxes(120 * 72)));
    check_layout(svg::render(study_boxes(240)));
    svg::heat_map heat;
    heat.title = long_map + ": max_a Q and greedy actions (" + long_config +
                 ", 5000 episodes, seed index 19)";
    heat.width = 20;
    heat.height = 20;
    heat.values.assign(400, -113.456789);
    heat.values[0] = -0.000123456;
    heat.value_label = "max_a Q(s, a)";
    check_layout(svg::render(heat));
    pathfinder::grid g{20, 20};
    svg::map_figure map;
    map.title = long_map +
                ": A* (114 steps) and the learned greedy path (1000 steps, did not reach the goal)";
    map.map = &g;
    map.paths.push_back({"A*", {{0, 0}, {1, 0}}});
    map.paths.push_back({"expected-sarsa greedy", {{0, 0}, {0, 1}}});
    map.start = pathfinder::point{0, 0};
    map.goal = pathfinder::point{19, 19};
    check_layout(svg::render(map));
    check_layout(svg::render(svg::box_plot{}));
    check_layout(svg::render(svg::line_chart{}));
    check_layout(svg::detail::no_data_document(heat.title));
}

TEST_CASE("random labels and canvas sizes never put text off the canvas or on other text",
          "[io][svg][layout]") {
    // Fixed seed: 200 charts and box plots with words of random length, widths 240 to 1200.
    pathfinder::rng random{20261216};
    const auto words = [&](std::uint32_t most) {
        std::string s;
        const std::uint32_t n = random.uniform_below(most + 1);
        for (std::uint32_t w = 0; w < n; ++w) {
            if (w != 0) { s += ' '; }
            const std::uint32_t len = 1 + random.uniform_below(14);
            for (std::uint32_t c = 0; c < len; ++c) {
                s += static_cast<char>('A' + random.uniform_below(58));
            }
        }
        return s;
    };
    for (int trial = 0; trial < 100; ++trial) {
        svg::line_chart chart;
        chart.title = words(30);
        chart.x_label = words(8);
        chart.y_label = words(8);
        chart.width = 240 + static_cast<int>(random.uniform_below(961));
        chart.height = 180 + static_cast<int>(random.uniform_below(500));
        chart.log_x = random.bernoulli(0.3);
        chart.caption = words(40);
        const std::uint32_t n = random.uniform_below(10);
        for (std::uint32_t k = 0; k < n; ++k) {
            svg::series s;
            s.label = words(6);
            const std::uint32_t points = 1 + random.uniform_below(40);
            const double scale = std::pow(10.0, static_cast<double>(random.uniform_below(12)) - 4);
            for (std::uint32_t i = 0; i < points; ++i) {
                s.x.push_back(1 + i * scale);
                s.y.push_back(random.uniform01() * scale);
            }
            if (random.bernoulli(0.5)) {
                s.low = s.y;
                s.high = s.y;
                for (double &v : s.high) {
                    v += scale;
                }
            }
            if (random.bernoulli(0.3)) { s.stopped_at = s.x.back(); }
            chart.lines.push_back(s);
        }
        if (random.bernoulli(0.5)) { chart.references.push_back({words(5), random.uniform01()}); }
        const std::string s = svg::render(chart);
        CAPTURE(trial);
        check_document(s);
        check_layout(s);

        svg::box_plot plot;
        plot.title = words(20);
        plot.y_label = words(5);
        plot.width = 240 + static_cast<int>(random.uniform_below(961));
        plot.height = 180 + static_cast<int>(random.uniform_below(500));
        const std::uint32_t groups = random.uniform_below(80);
        for (std::uint32_t i = 0; i < groups; ++i) {
            plot.groups.push_back({words(4), {random.uniform01(), random.uniform01()}});
        }
        const std::string b = svg::render(plot);
        check_document(b);
        check_layout(b);
    }
}

TEST_CASE("a chart of more than four series is drawn as panels of at most four",
          "[io][svg][layout]") {
    const auto chart = study_curves(8, 30);
    const auto panels = svg::split_into_panels(chart);
    REQUIRE(panels.panels.size() == 2);
    CHECK(panels.panels[0].lines.size() == 4);
    CHECK(panels.panels[1].lines.size() == 4);
    CHECK(panels.panels[1].lines[0].label == chart.lines[4].label);
    const std::string s = svg::render(chart);
    save("layout_panels.svg", s);
    check_document(s);
    CHECK(s == svg::render(panels));
    CHECK(count(s, "class=\"panel\"") == 2);
    CHECK(count(s, "class=\"line\"") == 8);
    CHECK(s.find(">(a) series 1-4 of 8</text>") != std::string::npos);
    // A caller's panel of six lines is split too: four and two.
    svg::line_panels given;
    given.panels.push_back(study_curves(6, 30));
    given.panels[0].title = "alpha 0.1";
    const std::string split = svg::render(given);
    check_layout(split);
    CHECK(count(split, "class=\"panel\"") == 2);
    CHECK(count(split, "class=\"line\"") == 6);
    CHECK(split.find(">alpha 0.1 (2 of 2)</text>") != std::string::npos);
    // Within a panel the four lines differ in colour, dash pattern and marker shape.
    const std::string one = svg::render(study_curves(4, 30));
    const std::regex line_re{
        "class=\"line\" d=\"[^\"]*\" fill=\"none\" stroke=\"(#[0-9A-Fa-f]{6})\"[^>]*?( "
        "stroke-dasharray=\"([^\"]*)\")?/>"};
    std::vector<std::string> colours, dashes;
    for (auto it = std::sregex_iterator(one.begin(), one.end(), line_re);
         it != std::sregex_iterator(); ++it) {
        colours.push_back((*it)[1]);
        dashes.push_back((*it)[3]);
    }
    REQUIRE(colours.size() == 4);
    for (std::size_t a = 0; a < 4; ++a) {
        for (std::size_t b = a + 1; b < 4; ++b) {
            CHECK(colours[a] != colours[b]);
            CHECK(dashes[a] != dashes[b]);
        }
    }
    // Marker shapes: circles, squares and two kinds of path (triangle, diamond) in the data.
    CHECK(std::regex_search(one, std::regex{"<circle [^>]*class=\"marker\""}));
    CHECK(std::regex_search(one, std::regex{"<rect [^>]*class=\"marker\""}));
    CHECK(count(one, "Z\" class=\"marker\"") >= 2);
}

TEST_CASE("reference lines, early stops and error bars are drawn and named in the legend",
          "[io][svg][line]") {
    const std::string s = svg::render(study_curves(2, 9));
    save("layout_reference_stop.svg", s);
    check_document(s);
    // The reference line in the plot and in the legend.
    CHECK(count(s, "class=\"reference\"") == 2);
    CHECK(s.find(">A* optimum (114 steps)</text>") != std::string::npos);
    // Series 1 stopped at its last point, episode 25 + 50 * 8 = 425; the axis still reaches 5000.
    CHECK(count(s, "class=\"stop\"") == 2); // the mark at the last point and the legend key
    CHECK(s.find("(stopped early at episode 425)") != std::string::npos);
    CHECK(s.find(">5000</text>") != std::string::npos);
    // Nine points a series: error bars rather than bands.
    CHECK(count(s, "class=\"error-bar\"") == 2);
    CHECK(count(s, "class=\"band\"") == 0);
    auto banded = study_curves(2, 9);
    banded.intervals = svg::interval_style::band;
    CHECK(count(svg::render(banded), "class=\"band\"") == 2);
    CHECK(count(svg::render(study_curves(2, 13)), "class=\"band\"") == 2);
}

TEST_CASE("every SVG in $PATHFINDER_CHECK_FIGURES passes the layout checks",
          "[io][svg][layout][files]") {
    // Point it at a study's figures directory: PATHFINDER_CHECK_FIGURES=results/figures test_study
    // '[files]'.
    const char *dir = std::getenv("PATHFINDER_CHECK_FIGURES");
    if (dir == nullptr) {
        WARN("PATHFINDER_CHECK_FIGURES is not set: no study output checked");
        return;
    }
    std::size_t files = 0;
    for (const auto &entry : std::filesystem::directory_iterator{dir}) {
        if (entry.path().extension() != ".svg") { continue; }
        std::ifstream in{entry.path(), std::ios::binary};
        const std::string s{std::istreambuf_iterator<char>{in}, std::istreambuf_iterator<char>{}};
        CAPTURE(entry.path().string());
        check_document(s);
        check_layout(s);
        ++files;
    }
    CHECK(files > 0);
}
