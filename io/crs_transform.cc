// PROJ's C API behind RAII handles. The operation is chosen once: PROJ's candidates from
// the system to EPSG:4979, ballpark ones excluded and those with missing grids kept
// (sorted last), so that the best candidate either has its grids or names the one it
// lacks, instead of PROJ falling back silently to a zero geoid at run time.
#include "io/crs_transform.h"

#include <proj.h>
#include <proj_experimental.h>

#include <cmath>
#include <memory>

namespace boresight::io {
namespace {

struct ContextDeleter {
  void operator()(PJ_CONTEXT* c) const { proj_context_destroy(c); }
};
struct PjDeleter {
  void operator()(PJ* p) const { proj_destroy(p); }
};
struct ListDeleter {
  void operator()(PJ_OBJ_LIST* l) const { proj_list_destroy(l); }
};
struct FactoryDeleter {
  void operator()(PJ_OPERATION_FACTORY_CONTEXT* f) const {
    proj_operation_factory_context_destroy(f);
  }
};
using Context = std::unique_ptr<PJ_CONTEXT, ContextDeleter>;
using Pj = std::unique_ptr<PJ, PjDeleter>;

std::string LastError(PJ_CONTEXT* ctx) {
  const int err = proj_context_errno(ctx);
  const char* text = err != 0 ? proj_context_errno_string(ctx, err) : nullptr;
  return text != nullptr ? text : "no reason given";
}

std::string NameOf(const PJ* obj) {
  const char* name = proj_get_name(obj);
  return name != nullptr ? name : "unnamed";
}

// A 2D system as 3D, so that its height passes through datum shifts as an ellipsoidal
// height instead of being dropped.
Pj To3D(PJ_CONTEXT* ctx, Pj crs) {
  const PJ_TYPE type = proj_get_type(crs.get());
  Pj out;
  if (type == PJ_TYPE_GEOGRAPHIC_2D_CRS)
    out.reset(proj_crs_promote_to_3D(ctx, nullptr, crs.get()));
  else if (type == PJ_TYPE_PROJECTED_CRS) {
    Pj cs(proj_crs_get_coordinate_system(ctx, crs.get()));
    if (cs && proj_cs_get_axis_count(ctx, cs.get()) == 2)
      out.reset(
          proj_crs_create_projected_3D_crs_from_2D(ctx, nullptr, crs.get(), nullptr));
  }
  return out ? std::move(out) : std::move(crs);
}

}  // namespace

struct CrsTransform::Impl {
  Context ctx;
  Pj op;  // system -> EPSG:4979, GIS axis order; destroyed before its context
};

CrsTransform::CrsTransform(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CrsTransform::~CrsTransform() = default;

std::unique_ptr<CrsTransform> CrsTransform::Create(const std::string& definition,
                                                   const std::string& vertical,
                                                   std::string* error) {
  auto impl = std::make_unique<Impl>();
  impl->ctx.reset(proj_context_create());
  PJ_CONTEXT* ctx = impl->ctx.get();
  if (ctx == nullptr) {
    *error = "expected a PROJ context, found none (out of memory?)";
    return nullptr;
  }
  // PROJ would print its own messages on stderr; ours name the file instead.
  proj_log_level(ctx, PJ_LOG_NONE);
  proj_context_set_enable_network(ctx, 0);
  Pj crs(proj_create(ctx, definition.c_str()));
  if (!crs || !proj_is_crs(crs.get())) {
    // PROJ's text for an unknown code is "Unknown error (code 4096)": say what it means.
    std::string why = crs ? "a coordinate operation, not a reference system: a PROJ "
                            "string needs +type=crs"
                          : LastError(ctx);
    if (why.rfind("Unknown error", 0) == 0)
      why = "not in PROJ's database, nor a PROJ string or WKT it parses";
    *error = "expected a reference system PROJ knows, found '" + definition + "' (" +
             why + ")";
    return nullptr;
  }
  if (proj_get_type(crs.get()) == PJ_TYPE_VERTICAL_CRS) {
    *error = "expected a horizontal or compound reference system, found the vertical '" +
             NameOf(crs.get()) + "' alone";
    return nullptr;
  }
  if (!vertical.empty()) {
    Pj vert(proj_create(ctx, vertical.c_str()));
    if (!vert || proj_get_type(vert.get()) != PJ_TYPE_VERTICAL_CRS) {
      *error =
          "expected a vertical reference system PROJ knows, found '" + vertical + "'";
      return nullptr;
    }
    Pj horizontal = proj_get_type(crs.get()) == PJ_TYPE_COMPOUND_CRS
                        ? Pj(proj_crs_get_sub_crs(ctx, crs.get(), 0))
                        : std::move(crs);
    crs.reset(proj_create_compound_crs(
        ctx, (NameOf(horizontal.get()) + " + " + NameOf(vert.get())).c_str(),
        horizontal.get(), vert.get()));
    if (!crs) {
      *error = "expected '" + definition + "' with '" + vertical +
               "' to make a compound system, found " + LastError(ctx);
      return nullptr;
    }
  }
  const bool has_vertical = proj_get_type(crs.get()) == PJ_TYPE_COMPOUND_CRS;
  const std::string name = NameOf(crs.get());
  std::string vertical_unit = "metre";
  double vertical_unit_m = 1.0;
  if (has_vertical) {
    Pj vert(proj_crs_get_sub_crs(ctx, crs.get(), 1));
    Pj cs(vert ? proj_crs_get_coordinate_system(ctx, vert.get()) : nullptr);
    const char* unit = nullptr;
    if (cs &&
        proj_cs_get_axis_info(ctx, cs.get(), 0, nullptr, nullptr, nullptr,
                              &vertical_unit_m, &unit, nullptr, nullptr) &&
        unit != nullptr)
      vertical_unit = unit;
  }
  crs = To3D(ctx, std::move(crs));
  Pj wgs84(proj_create(ctx, "EPSG:4979"));
  std::unique_ptr<PJ_OPERATION_FACTORY_CONTEXT, FactoryDeleter> factory(
      proj_create_operation_factory_context(ctx, nullptr));
  if (!wgs84 || !factory) {
    *error = "expected PROJ's database (proj.db) with EPSG:4979, found " + LastError(ctx);
    return nullptr;
  }
  proj_operation_factory_context_set_grid_availability_use(
      ctx, factory.get(), PROJ_GRID_AVAILABILITY_USED_FOR_SORTING);
  proj_operation_factory_context_set_allow_ballpark_transformations(ctx, factory.get(),
                                                                    0);
  proj_operation_factory_context_set_spatial_criterion(
      ctx, factory.get(), PROJ_SPATIAL_CRITERION_PARTIAL_INTERSECTION);
  std::unique_ptr<PJ_OBJ_LIST, ListDeleter> ops(
      proj_create_operations(ctx, crs.get(), wgs84.get(), factory.get()));
  if (!ops || proj_list_get_count(ops.get()) == 0) {
    *error = "expected a transformation from '" + name +
             "' to WGS 84 (EPSG:4979) that is not a ballpark one (a geoid taken as "
             "zero), found none";
    return nullptr;
  }
  Pj op(proj_list_get(ctx, ops.get(), 0));
  const int n_grids = op ? proj_coordoperation_get_grid_used_count(ctx, op.get()) : 0;
  for (int i = 0; i < n_grids; ++i) {
    const char *short_name = nullptr, *full_name = nullptr, *package = nullptr,
               *url = nullptr;
    int direct = 0, open = 0, available = 0;
    if (proj_coordoperation_get_grid_used(ctx, op.get(), i, &short_name, &full_name,
                                          &package, &url, &direct, &open, &available) &&
        !available) {
      *error = "expected the grid '" + std::string(short_name ? short_name : "?") +
               "' that PROJ needs from '" + name +
               "' to WGS 84 installed (proj-data; the network is off), found it missing";
      return nullptr;
    }
  }
  if (!op || !proj_coordoperation_is_instantiable(ctx, op.get())) {
    *error = "expected a usable transformation from '" + name + "' to WGS 84, found " +
             LastError(ctx);
    return nullptr;
  }
  impl->op.reset(proj_normalize_for_visualization(ctx, op.get()));
  if (!impl->op) {
    *error = "expected the transformation from '" + name + "' in GIS axis order, found " +
             LastError(ctx);
    return nullptr;
  }
  std::unique_ptr<CrsTransform> t(new CrsTransform(std::move(impl)));
  t->name_ = name;
  t->operation_ = NameOf(op.get());
  t->has_vertical_ = has_vertical;
  t->vertical_unit_ = vertical_unit;
  t->vertical_unit_m_ = vertical_unit_m;
  return t;
}

namespace {

bool Trans(PJ_CONTEXT* ctx, PJ* op, PJ_DIRECTION dir, double a, double b, double c,
           PJ_COORD* out, std::string* error) {
  proj_errno_reset(op);
  *out = proj_trans(op, dir, proj_coord(a, b, c, HUGE_VAL));
  if (proj_errno(op) != 0 || !std::isfinite(out->xyz.x) || !std::isfinite(out->xyz.y) ||
      !std::isfinite(out->xyz.z)) {
    const int err = proj_errno(op);
    const char* why = err != 0 ? proj_context_errno_string(ctx, err) : nullptr;
    *error = std::string("PROJ could not transform the point (") +
             (why != nullptr ? why : "outside the system's domain") + ")";
    return false;
  }
  return true;
}

}  // namespace

bool CrsTransform::ToWgs84(double x, double y, double h, double* lat_deg, double* lon_deg,
                           double* h_m, std::string* error) const {
  PJ_COORD c;
  if (!Trans(impl_->ctx.get(), impl_->op.get(), PJ_FWD, x, y, h, &c, error)) return false;
  *lon_deg = c.xyz.x;
  *lat_deg = c.xyz.y;
  *h_m = c.xyz.z;
  return true;
}

bool CrsTransform::FromWgs84(double lat_deg, double lon_deg, double h_m, double* x,
                             double* y, double* h, std::string* error) const {
  PJ_COORD c;
  if (!Trans(impl_->ctx.get(), impl_->op.get(), PJ_INV, lon_deg, lat_deg, h_m, &c, error))
    return false;
  *x = c.xyz.x;
  *y = c.xyz.y;
  *h = c.xyz.z;
  return true;
}

}  // namespace boresight::io
