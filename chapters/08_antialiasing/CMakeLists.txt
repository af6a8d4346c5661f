find_package(Threads REQUIRED)
raystep_add_chapter(08_antialiasing LIBRARIES Threads::Threads)
