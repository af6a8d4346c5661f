find_package(Threads REQUIRED)
raystep_add_chapter(09_refraction LIBRARIES raystep_scene_files Threads::Threads)
