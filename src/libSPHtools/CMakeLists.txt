# SPHtools: the pre/post-processing side of the toolkit (expressions, shapes,
# particle generation). Unlike libSPH it may use third-party libraries.

find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

# A glob, so that files added to these folders (generation/ in particular)
# are built without editing this list; CONFIGURE_DEPENDS re-runs it when
# files appear or vanish.
file(GLOB SPHTOOLS_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/expressions/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.C
    ${CMAKE_CURRENT_SOURCE_DIR}/generation/*.C
)

add_library(SPHtools SHARED ${SPHTOOLS_SOURCES})

# Users include "expressions/Expression.H", "geometry/BoxShape.H", ...
target_include_directories(SPHtools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# muparser and Boost stay out of the public headers (Expression and
# PolygonShape hide them in their .C files), so users need neither.
target_link_libraries(SPHtools
    PUBLIC SPH
    PRIVATE PkgConfig::MUPARSER Boost::headers Threads::Threads
)
