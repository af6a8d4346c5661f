// png_tool: checks the PNGs the chapter programs write.
//   png_tool check FILE W H          decodes FILE, exits 1 unless it is a W x H RGB image
//   png_tool diff A B [LEVELS SHARE] exits 1 unless A and B have the same size and at most
//                                    SHARE (default 0.001) of their pixels differ by more than
//                                    LEVELS (default 1) in some channel
//   png_tool pixel FILE X Y          prints pixel (X, Y) of FILE as "R G B"
#include <stb/stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

struct Png {
    int width = 0, height = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> pixels{nullptr, stbi_image_free};
};

bool load(const char* path, Png& png)
{
    int channels = 0;
    png.pixels.reset(stbi_load(path, &png.width, &png.height, &channels, 3));
    if (!png.pixels) {
        std::fprintf(stderr, "png_tool: cannot decode %s: %s\n", path, stbi_failure_reason());
        return false;
    }
    return true;
}

int check(const char* path, int width, int height)
{
    Png png;
    if (!load(path, png)) return 1;
    if (png.width != width || png.height != height) {
        std::fprintf(stderr, "png_tool: %s is %dx%d, expected %dx%d\n", path, png.width,
                     png.height, width, height);
        return 1;
    }
    std::printf("%s: %dx%d PNG\n", path, width, height);
    return 0;
}

int diff(const char* a_path, const char* b_path, int levels, double share)
{
    Png a, b;
    if (!load(a_path, a) || !load(b_path, b)) return 1;
    if (a.width != b.width || a.height != b.height) {
        std::fprintf(stderr, "png_tool: %s is %dx%d but %s is %dx%d\n", a_path, a.width,
                     a.height, b_path, b.width, b.height);
        return 1;
    }
    const long pixels = long(a.width) * a.height;
    long differing = 0;
    int worst = 0;
    for (long i = 0; i < pixels; ++i) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(a.pixels.get()[i * 3 + c]) - int(b.pixels.get()[i * 3 + c])));
        worst = std::max(worst, d);
        if (d > levels) ++differing;
    }
    const double differing_share = double(differing) / double(pixels);
    std::printf("%s vs %s: %ld of %ld pixels differ by more than %d (share %.6f, allowed %.6f); "
                "largest difference %d\n",
                a_path, b_path, differing, pixels, levels, differing_share, share, worst);
    return differing_share <= share ? 0 : 1;
}

}  // namespace

int pixel(const char* path, int x, int y)
{
    Png png;
    if (!load(path, png)) return 1;
    if (x < 0 || y < 0 || x >= png.width || y >= png.height) {
        std::fprintf(stderr, "png_tool: (%d, %d) is outside %s (%dx%d)\n", x, y, path, png.width, png.height);
        return 1;
    }
    const unsigned char* p = png.pixels.get() + (static_cast<long>(y) * png.width + x) * 3;
    std::printf("%d %d %d\n", p[0], p[1], p[2]);
    return 0;
}

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "check" && argc == 5) return check(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
    if (mode == "diff" && (argc == 4 || argc == 6))
        return diff(argv[2], argv[3], argc == 6 ? std::atoi(argv[4]) : 1,
                    argc == 6 ? std::atof(argv[5]) : 0.001);
    if (mode == "pixel" && argc == 5) return pixel(argv[2], std::atoi(argv[3]), std::atoi(argv[4]));
    std::fprintf(stderr, "usage: png_tool check FILE W H | png_tool diff A B [LEVELS SHARE] | png_tool pixel FILE X Y\n");
    return 2;
}
