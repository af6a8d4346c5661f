// What a call costs: ns per call of every method in both precisions over one family, timed in
// passes that take turns between the methods, so that a slow moment of a shared machine falls
// on all of them alike rather than on whichever ran then.
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/methods.hpp"
#include "common/shell/report.hpp"

namespace raystep {

// One timed pass: `intersect` called `repeats` times on every case, in ns per call. The sum of
// the results keeps the compiler from dropping the calls.
template <typename T, typename Call>
double time_pass(const Inputs<T>& in, const Call& intersect, int repeats)
{
    const std::size_t n = in.radius.size();
    T sum = 0;
    const Stopwatch watch;
    for (int rep = 0; rep < repeats; ++rep)
        for (std::size_t i = 0; i < n; ++i) {
            const std::optional<T> t =
                intersect(in.origin[i], in.direction[i], in.centre[i], in.radius[i], in.tmin[i]);
            sum += t ? *t : T(1);
        }
    const double ns = watch.elapsed_ms() * 1e6 / (static_cast<double>(repeats) * static_cast<double>(n));
    volatile T sink = sum;
    static_cast<void>(sink);
    return ns;
}

// Fills in ns_per_call of one family's rows (`rows`: every method in float, then every method
// in double, in the list's order): the median of `passes` passes of about 20,000 calls each.
inline void time_family(const std::vector<LabCase>& cases, int passes, Row* rows)
{
    const Inputs<float> f = inputs_in<float>(cases);
    const Inputs<double> d = inputs_in<double>(cases);
    const int repeats =
        static_cast<int>(std::max<std::size_t>(1, 20000 / std::max<std::size_t>(1, cases.size())));
    std::vector<std::vector<double>> ns(std::size_t{2} * kMethodCount);
    for (int p = 0; p < passes; ++p)
        for_each_method([&](const auto& method, int index) {
            ns[static_cast<std::size_t>(index)].push_back(time_pass(f, method.intersect, repeats));
            ns[static_cast<std::size_t>(kMethodCount + index)].push_back(
                time_pass(d, method.intersect, repeats));
        });
    for (std::size_t k = 0; k < ns.size(); ++k) rows[k].ns_per_call = median(ns[k]);
}

}  // namespace raystep
