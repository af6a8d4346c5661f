# The reference answers are computed in binary128 (__float128), whose square root comes from
# GCC's libquadmath (Debian: part of gcc, no extra package). Both g++ and clang++ link it.
raystep_add_chapter(03_algebraic_vs_geometric LIBRARIES quadmath)
