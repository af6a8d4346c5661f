// libFuzzer target: the three ray-sphere intersections (common/sphere_*.hpp), in float and
// in double. Bytes -> origin, direction, centre, radius, tmin; the properties and the error
// bound they are held to are in tests/unit/support/intersection_properties.hpp.
//
// The first byte picks the precision and how the other bytes become numbers: raw bit
// patterns (every NaN, infinity and subnormal there is), or sign, exponent in [-30, 41] and
// mantissa bits (numbers in the safe range, where the bound and the agreement are checked).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "tests/unit/support/intersection_properties.hpp"

namespace {

using namespace raystep::properties;

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    template <typename T>
    T raw()
    {
        unsigned char buffer[sizeof(T)] = {};
        for (unsigned char& b : buffer) b = next();
        T value;
        std::memcpy(&value, buffer, sizeof value);
        return value;
    }

    template <typename T>
    T shaped()
    {
        const std::uint8_t head = next();
        if (head == 0) return T(0);
        const int exponent = static_cast<int>(head % 72) - 30;
        const std::uint32_t bits = static_cast<std::uint32_t>(next()) << 16 |
                                   static_cast<std::uint32_t>(next()) << 8 | next();
        const T value = std::ldexp(T(1) + T(bits) / T(1 << 24), exponent);
        return (head & 0x80) ? -value : value;
    }

private:
    std::uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }

    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

Tally tally[2];  // float, double

// At exit, how many inputs reached each check (docs/robustness.md quotes these).
const bool print_tally_at_exit = [] {
    std::atexit([] {
        for (int i = 0; i < 2; ++i)
            std::fprintf(stderr,
                         "tally %s: inputs %llu, in safe range %llu, robust hits checked against "
                         "the bound %llu, well-conditioned %llu (hits agreeing %llu, misses "
                         "agreeing %llu), all three agreeing (|f| <= 8 r) %llu\n",
                         i == 0 ? "float" : "double",
                         static_cast<unsigned long long>(tally[i].inputs),
                         static_cast<unsigned long long>(tally[i].safe_range),
                         static_cast<unsigned long long>(tally[i].robust_hits_bounded),
                         static_cast<unsigned long long>(tally[i].well_conditioned),
                         static_cast<unsigned long long>(tally[i].agreed_hits),
                         static_cast<unsigned long long>(tally[i].agreed_misses),
                         static_cast<unsigned long long>(tally[i].all_three_agreed));
    });
    return true;
}();

template <typename T>
void run(Bytes& bytes, bool shaped)
{
    T v[11];
    for (T& x : v) x = shaped ? bytes.shaped<T>() : bytes.raw<T>();
    const Input<T> in{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9], v[10]};
    const std::string problem = check(in, &tally[sizeof(T) == 4 ? 0 : 1]);
    if (!problem.empty()) {
        std::cerr << "fuzz_intersect (" << (sizeof(T) == 4 ? "float" : "double")
                  << "): " << problem << "\n  " << describe(in) << "\n";
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    Bytes bytes(data + 1, size - 1);
    const bool shaped = (data[0] & 1) != 0;
    if (data[0] & 2)
        run<double>(bytes, shaped);
    else
        run<float>(bytes, shaped);
    return 0;
}
