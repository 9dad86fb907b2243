// pagmo2 (Debian libpagmo-dev 2.18): the space as an integer problem, the
// designs evaluated a generation at a time through a batch evaluator (bfe),
// NSGA-II evolved one generation per call so the budget is checked between
// generations. (The only file that includes pagmo.)
#include <algorithm>
#include <cmath>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include "apps/explore/internal.h"

namespace svp::explore_impl {

namespace {

// Every decision variable is an integer: the index of its key's value.
// pagmo copies problems and evaluators: both point at the one Evaluator.
struct SpaceProblem {
    Evaluator* ev = nullptr;
    pagmo::vector_double fitness(const pagmo::vector_double& x) const { return ev->batch(x); }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        return {pagmo::vector_double(ev->dims, 0.0), ev->upper};
    }
    pagmo::vector_double::size_type get_nobj() const { return ev->nobj; }
    pagmo::vector_double::size_type get_nix() const { return ev->dims; }
    std::string get_name() const { return "stereo-vp design space"; }
};

// A generation's designs at once: the evaluator runs the new ones in parallel.
struct SpaceBfe {
    Evaluator* ev = nullptr;
    pagmo::vector_double operator()(const pagmo::problem&, const pagmo::vector_double& dvs) const { return ev->batch(dvs); }
    std::string get_name() const { return "stereo-vp point runner"; }
};

}  // namespace

std::string search(Evaluator& ev, size_t budget, size_t space, int population, unsigned seed,
                   const std::function<size_t()>& evaluated, unsigned& generations) {
    // A search that asks only for designs it has already seen (converged on a
    // small space) stops after this many generations; they cost no simulation.
    constexpr unsigned kStall = 100;
    constexpr unsigned kMaxGenerations = 100000;
    pagmo::problem prob{SpaceProblem{&ev}};
    const pagmo::bfe bfe{SpaceBfe{&ev}};
    // NSGA-II's integer mutation draws a new value uniformly (a random
    // restart of that key): at 0.15/dims per variable (0.05 for three keys)
    // the search found more of the fronts of tests/explore's and the README's
    // spaces than at the usual 1/dims (measured over 8 seeds, README
    // "stereo-vp explore"); SBX crossover as in NSGA-II's paper (0.95, eta 10).
    pagmo::nsga2 algo(1u, 0.95, 10., 0.15 / double(ev.dims), 50., seed);
    algo.set_bfe(bfe);
    ev.generation = 0;
    pagmo::population pop(prob, bfe, pagmo::population::size_type(population), seed);
    generations = 0;
    unsigned stall = 0;
    for (;;) {
        const size_t n = evaluated();
        if (n >= budget) return "budget spent";
        if (n >= space) return "every design of the space evaluated";
        if (stall >= kStall) return "converged: " + std::to_string(kStall) + " generations without a new design";
        if (generations >= kMaxGenerations) return "generation limit";
        ev.generation = ++generations;
        pop = algo.evolve(pop);
        stall = evaluated() == n ? stall + 1 : 0;
    }
}

}  // namespace svp::explore_impl
