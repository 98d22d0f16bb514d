// certmesh/certmesh.hpp — the public API in one header.
//
//   read    io::read_curve_json (curve JSON, FORMATS.md), io::read_svg (SVG drawings),
//           io::read_mesh_any (our exact JSON or Gmsh MSH), io::read_poly_file (Triangle)
//   mesh    pipeline::mesh_curves(CurveInput, MeshOptions[, RunObserver]) -> MeshResult
//           (paper Sec. 5.2: a certified order-n mesh and its statistics);
//           pipeline::mesh_pslg for Triangle-style quality meshing of a PSLG
//   verify  verify::verify_mesh(Mesh, VerifyOptions) -> VerifyReport: the oracle for any
//           higher-order triangle mesh (validity, scaled Jacobian, MIPS, conformity)
//   angles  MeshElement::angle_lower (exact cot of the smallest corner angle),
//           pipeline::smallest_angle_away_from_sharp, cot_angle_degrees_below (certified
//           degrees, geom/angle_degrees.hpp), MeshOptions::min_angle_degrees (Appendix E)
//   write   io::write_mesh_json_file, io::write_msh_file, io::write_vtu_file
//   errors  InputError (with ErrorSite: file, line, curves, point, item) and LimitError
//           (limit(): the option), exact/error.hpp
// Numbers are exact: Rational and Integer (exact/number.hpp), Point2 (geom/point.hpp).
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/exact/gmp_pool.hpp"
#include "certmesh/exact/number.hpp"
#include "certmesh/geom/angle_degrees.hpp"
#include "certmesh/io/curve_json.hpp"
#include "certmesh/io/gmsh_msh.hpp"
#include "certmesh/io/mesh_json.hpp"
#include "certmesh/io/mesh_reader.hpp"
#include "certmesh/io/svg_input.hpp"
#include "certmesh/io/triangle_files.hpp"
#include "certmesh/io/vtk_vtu.hpp"
#include "certmesh/model/curve_input.hpp"
#include "certmesh/model/mesh.hpp"
#include "certmesh/pipeline/mesher.hpp"
#include "certmesh/pipeline/guarantees.hpp"
#include "certmesh/pipeline/min_angle.hpp"
#include "certmesh/pipeline/pslg_mesher.hpp"
#include "certmesh/verify/verify_mesh.hpp"
