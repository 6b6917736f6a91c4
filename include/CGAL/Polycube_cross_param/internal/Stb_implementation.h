// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// stb's implementation for programs that do not link Debian's compiled libstb (libstb.so).
// Include it in exactly ONE translation unit, with CGAL_PCP_STB_IMPLEMENTATION defined:
//   #define CGAL_PCP_STB_IMPLEMENTATION
//   #include <CGAL/Polycube_cross_param/internal/Stb_implementation.h>
// Without the macro this header only declares stb's functions (as Image_io.h does), so a header
// that includes it by accident does not define them twice.
#ifndef CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_STB_IMPLEMENTATION_H
#define CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_STB_IMPLEMENTATION_H

#include <stb_image.h>
#include <stb_image_write.h>

#ifdef CGAL_PCP_STB_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
// stb's headers compile the implementation again whenever they are included with these macros.
#undef STB_IMAGE_IMPLEMENTATION
#undef STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
#endif

#endif // CGAL_POLYCUBE_CROSS_PARAM_INTERNAL_STB_IMPLEMENTATION_H
