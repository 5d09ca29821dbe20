# The Bullet engine (Debian's libbullet-dev 3.24, single precision like V-REP's 2.83): the only
# library that includes Bullet's headers; it needs no Simbody. Bullet's libraries by path, as
# MuJoCo's, so the installed package's static archive names no imported target.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WALKOPT_BULLET REQUIRED bullet)
file(GLOB WALKOPT_ENV_BULLET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(walkopt_env_bullet STATIC ${WALKOPT_ENV_BULLET_SOURCES})
target_link_libraries(walkopt_env_bullet PUBLIC walkopt_env_core
                                         PRIVATE ${WALKOPT_BULLET_LINK_LIBRARIES})
target_include_directories(walkopt_env_bullet SYSTEM PRIVATE ${WALKOPT_BULLET_INCLUDE_DIRS})
target_compile_options(walkopt_env_bullet PRIVATE ${WALKOPT_BULLET_CFLAGS_OTHER})
