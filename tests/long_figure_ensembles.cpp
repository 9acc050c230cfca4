// The threshold figures as the shipped sweeps run them: ensembles of 5 members under the default
// integrator (issue 24, docs/ensembles.md). What these assert is what the last bits cannot move:
// the fraction of members per verdict, where its 95 % Wilson interval lies against 50 %, and a
// threshold bracketed by the cases on either side. Label "long": each runs a whole sweep.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/sweep_table.hpp"
#include "cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace opendraw;
using namespace opendraw::testing;

namespace {

struct Case {
    std::string label;
    int steady = 0, runaway = 0, broke = 0, members = 0;
    double p_fail = 0, low = 0, high = 0;  // P(runaway or break) and its interval
    bool fails() const { return low > 0.5; }   // the interval lies above 50 %
    bool holds() const { return high < 0.5; }  // below
};

std::vector<Case> run_ensemble_sweep(const std::string& name) {
    const fs::path dir = scratch_dir("figure_ensemble_" + name);
    const CommandResult r = run_opendraw(OPENDRAW_SOURCE_DIR, "sweep scenes/" + name + ".sweep.yaml --quiet --out " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Table t = read_table(dir / "ensemble.csv");
    std::vector<Case> cases;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        Case c;
        c.label = t.rows[i][t.column("label")];
        c.steady = static_cast<int>(*t.number(i, "steady"));
        c.runaway = static_cast<int>(*t.number(i, "runaway"));
        c.broke = static_cast<int>(*t.number(i, "break"));
        c.members = static_cast<int>(*t.number(i, "members"));
        c.p_fail = *t.number(i, "p_runaway_or_break");
        c.low = *t.number(i, "p_low_runaway_or_break");
        c.high = *t.number(i, "p_high_runaway_or_break");
        std::printf("%s %s: %d steady, %d runaway, %d break of %d; P(runaway or break) %.2f (%.2f-%.2f)\n", name.c_str(),
                    c.label.c_str(), c.steady, c.runaway, c.broke, c.members, c.p_fail, c.low, c.high);
        cases.push_back(c);
    }
    fs::remove_all(dir);
    return cases;
}

}  // namespace

// Fig 13: the 3 s drop recovers in every member and the 5 s drop runs away (or breaks) in every
// member, so the duration threshold is bracketed by them: both intervals exclude 50 %. The 4 s
// drop, which the paper has recovering, is printed, not pinned.
TEST(FigureEnsembles, Fig13_3sDropHoldsAnd5sDropFails) {
    const std::vector<Case> c = run_ensemble_sweep("fig13_modulus_drop");
    ASSERT_EQ(c.size(), 3u);
    EXPECT_TRUE(c[0].holds()) << c[0].label;
    EXPECT_TRUE(c[2].fails()) << c[2].label;
}

// Fig 15: the 5 s hold recovers in every member and the longest holds (8, 9 and 10 s) run away (or
// break) in every member, as in the paper, so the hold threshold is bracketed inside the sweep.
// The 6 and 7 s holds are printed: under the default integrator and the any_node take-up they fail
// too (docs/ensembles.md), where the paper's 6 and 7 s recover.
TEST(FigureEnsembles, Fig15_5sHoldsAndLongHoldsFail) {
    const std::vector<Case> c = run_ensemble_sweep("fig15_grammage");
    ASSERT_EQ(c.size(), 6u);
    EXPECT_TRUE(c[0].holds()) << c[0].label;
    for (std::size_t i = 3; i < 6; ++i) EXPECT_TRUE(c[i].fails()) << c[i].label;
}
