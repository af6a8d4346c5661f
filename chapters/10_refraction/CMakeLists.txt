find_package(Threads REQUIRED)
raystep_add_chapter(10_refraction LIBRARIES Threads::Threads)
