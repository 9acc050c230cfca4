// The refinement of an event's crossing with accurate steps (integrate/event_location.cpp), on
// margins given as functions of s, its "no event" verdict inside a step, and a failed step.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "integrate/event_location.hpp"

using namespace opendraw;

// A margin at its rounding noise: s - 0.3 on a grid of 1e-10, so it is exactly 0 over a band at
// the crossing (as the attach margin r2 - |r| / a0 is, at 6e-14). The crossing must still be
// found past it within the tolerance (1e-13 s over a 1e-5 s step: 1e-8 in s) in a few steps.
TEST(EventRefinement, AMarginExactlyZeroAtTheCrossingIsSteppedPast) {
    const double H = 1e-5, grid = 1e-10, s_tol = 1e-13 / H;
    auto g = [&](double s) { return std::floor((s - 0.3) / grid) * grid; };
    int calls = 0;
    double kept_s = -1.0, last_s = -1.0;
    auto margin_after_step = [&](double s) {
        ++calls;
        last_s = s;
        return g(s);
    };
    // The interpolant's guess a little short, with the true slope.
    const RefinedEvent r = refine_event_by_steps(H, 0.3 - 2e-9, 1.0, margin_after_step, [&] { kept_s = last_s; });
    EXPECT_TRUE(r.holds);
    EXPECT_EQ(r.s, kept_s);
    EXPECT_GT(g(r.s), 0.0) << "the state handed back is past the crossing";
    EXPECT_LT(r.s - (0.3 + grid), s_tol) << r.s;
    EXPECT_LE(calls, 4);
}

// The secant converges on a smooth margin from a poor guess: the kept state is the nearest one
// past the crossing, within the tolerance of it.
TEST(EventRefinement, ConvergesOnASmoothMarginFromAPoorGuess) {
    const double H = 1e-5, s_tol = 1e-13 / H, root = 0.61803398875;
    auto g = [&](double s) { return std::exp(3.0 * (s - root)) - 1.0; };
    double kept_s = -1.0, last_s = -1.0;
    const RefinedEvent r = refine_event_by_steps(
        H, 0.5, 1.0, [&](double s) { return last_s = s, g(s); }, [&] { kept_s = last_s; });
    EXPECT_TRUE(r.holds);
    EXPECT_EQ(r.s, kept_s);
    EXPECT_GT(g(r.s), 0.0);
    EXPECT_LT(r.s - root, 2.0 * s_tol);
}

// A crossing where the margin is flat (here a triple root, as where a node's path meets roll 2
// almost tangentially): the secant converges only linearly there. The loop must still end at
// the crossing, not wherever an iteration cap leaves the bracket: on (b) at N = 160 a cap of 8
// left about 0.3 % of the events up to 1.8 us late (the earliest state past the crossing found
// so far), which the attach sequence then carried on (eps_T 4e-6 off at rtol 1e-7).
TEST(EventRefinement, ConvergesOnAFlatCrossing) {
    const double H = 1e-5, root = 0.61803398875;
    auto g = [&](double s) { return 1e6 * std::pow(s - root, 3); };
    double kept_s = -1.0, last_s = -1.0;
    int calls = 0;
    const RefinedEvent r = refine_event_by_steps(
        H, 0.9, 1.0, [&](double s) { return ++calls, last_s = s, g(s); }, [&] { kept_s = last_s; });
    EXPECT_TRUE(r.holds);
    EXPECT_EQ(r.s, kept_s);
    EXPECT_GT(g(r.s), 0.0);
    EXPECT_LT(r.s - root, 1e-6) << calls << " margin evaluations";  // 10 ps of the 10 us step
}

// With a margin tolerance the loop ends at the first state past the crossing whose margin is
// within it, aimed half the tolerance past the zero. From a guess short of the crossing (1e-4 of
// the step, the slope 5 % off) it needs no more iterates than resolving the time to 1e-13 s; from
// a guess just past it (2e-8 of the step, the interpolant's typical error) it keeps the first,
// where the time criterion steps on. The state handed back always holds the event.
TEST(EventRefinement, AMarginToleranceEndsAtTheFirstStateWithinIt) {
    const double H = 1e-5, root = 0.61803398875, margin_tol = 1e-7;
    auto g = [&](double s) { return std::exp(3.0 * (s - root)) - 1.0; };
    auto run = [&](double guess, double slope, double tol, int& calls) {
        double kept_s = -1.0, last_s = -1.0;
        calls = 0;
        const RefinedEvent r = refine_event_by_steps(
            H, guess, slope, [&](double s) { return ++calls, last_s = s, g(s); }, [&] { kept_s = last_s; }, 1.0, tol);
        EXPECT_TRUE(r.holds);
        EXPECT_EQ(r.s, kept_s);
        EXPECT_GT(g(r.s), 0.0) << "past the crossing";
        return r.s;
    };
    int calls_margin = 0, calls_time = 0;
    EXPECT_LE(g(run(root - 1e-4, 3.15, margin_tol, calls_margin)), margin_tol);
    EXPECT_LT(run(root - 1e-4, 3.15, 0.0, calls_time) - root, 2e-8);
    EXPECT_LE(calls_margin, calls_time);
    EXPECT_LE(g(run(root + 2e-8, 3.0, margin_tol, calls_margin)), margin_tol);
    EXPECT_LT(run(root + 2e-8, 3.0, 0.0, calls_time) - root, 2e-8);
    EXPECT_EQ(calls_margin, 1);
    EXPECT_GE(calls_time, 2);
}

// A point inside the step where the interpolant held the event (s_end < 1), and accurate steps
// never do: there is no event; the whole step is taken, its end stepped to and kept.
TEST(EventRefinement, AnInsideEventThatNoAccurateStepConfirmsIsNone) {
    const double H = 1e-5;
    double kept_s = -1.0, last_s = -1.0;
    const RefinedEvent r = refine_event_by_steps(
        H, 0.4, 1.0, [&](double s) { return last_s = s, -1e-3 - s * (1.0 - s); }, [&] { kept_s = last_s; }, 0.5);
    EXPECT_FALSE(r.holds);
    EXPECT_EQ(r.s, 1.0);
    EXPECT_EQ(kept_s, 1.0);
}

// A refinement step that fails (its margin NaN: a singular matrix or a non-finite state) gives
// no event state: the refinement throws, and the run ends as a numerical failure.
TEST(EventRefinement, AFailedStepEndsTheRunInsteadOfGivingAnEventState) {
    const double H = 1e-5;
    int kept = 0;
    auto fails_past = [](double s) { return s > 0.45 ? std::nan("") : s - 0.5; };
    EXPECT_THROW(refine_event_by_steps(H, 0.5, 1.0, fails_past, [&] { ++kept; }), std::runtime_error);
    auto fails_at_end = [](double s) { return s >= 1.0 ? std::nan("") : -1.0; };
    EXPECT_THROW(refine_event_by_steps(H, 0.4, 1.0, fails_at_end, [&] { ++kept; }, 0.5), std::runtime_error);
    EXPECT_EQ(kept, 0);
}
