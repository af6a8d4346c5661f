find_package(Threads REQUIRED)
raystep_add_chapter(08_antialiasing LIBRARIES raystep_scene_files Threads::Threads)
