# Module 'bezier' (see README Architecture). Add this module's .cpp files here.
bezier_sources = files(
  'triangle_ops.cpp',
  'triangle_integer.cpp',
  'triangle_product.cpp',
  'jacobian.cpp',
  'barycentric_extension.cpp',
  'bernstein.cpp',
  'curve_ops.cpp',
  'curve_shape.cpp',
  'curve_regularity.cpp',
  'direction_cone.cpp',
  'control_hull.cpp',
  'curve_intersection.cpp',
  'polynomial.cpp',
  'segment_curve_intersection.cpp',
  'curve_ray.cpp',
  'tangent_joint.cpp',
  'curve_box.cpp',
  'corner_angles.cpp',
  'rational_curve.cpp',
  'rational_triangle.cpp',
  'rational_jacobian.cpp',
  'weighted_curve.cpp',
)
bezier_lib = static_library('certmesh_bezier', bezier_sources,
  include_directories : inc, dependencies : [geom_dep])
bezier_dep = declare_dependency(link_with : bezier_lib, include_directories : inc,
  dependencies : [geom_dep])
