// Copyright (c) 2026 The Polycube_cross_param authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Entry header of the package. It documents the package; functions are declared here as they
// are implemented.
#ifndef CGAL_POLYCUBE_CROSS_PARAMETERIZE_H
#define CGAL_POLYCUBE_CROSS_PARAMETERIZE_H

/*!
\file polycube_cross_parameterize.h
\brief Entry header of the Polycube_cross_param package: polycube-based cross-parameterization
of two closed triangle meshes (Fan, Jin, Feng and Sun 2005).

The package is organised in stages (see the user manual); each stage has its own header under
<tt>CGAL/Polycube_cross_param/</tt> and can be used alone:

- <tt>Error.h</tt>: the exception type and exit-status conventions shared by all stages.
- <tt>Implicit_shapes.h</tt>: the package's own test and default shapes (implicit functions)
  and their deterministic meshing with CGAL Mesh_3 (not included here: Mesh_3 is heavy).
*/

#include <CGAL/Polycube_cross_param/Error.h>

#endif // CGAL_POLYCUBE_CROSS_PARAMETERIZE_H
