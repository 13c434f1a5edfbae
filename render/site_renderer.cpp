#include "render/site_renderer.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/label_font.hpp"
#include "render/link_poses.hpp"
#include "render/offscreen.hpp"

namespace tandem::render {
namespace {

// Colours: the ground by elevation, then cut toward blue and fill toward red-orange.
void ground_colour(double h, double change, float out[3]) {
  const double e = std::clamp(h / 2.5, 0.0, 1.0);
  double r = 0.52 + 0.22 * e, g = 0.49 + 0.13 * e, b = 0.40 + 0.02 * e;
  if (change < -0.03) {
    const double k = std::min(1.0, -change / 0.5);
    r += (0.25 - r) * k, g += (0.42 - g) * k, b += (0.85 - b) * k;
  } else if (change > 0.03) {
    const double k = std::min(1.0, change / 0.5);
    r += (0.9 - r) * k, g += (0.42 - g) * k, b += (0.15 - b) * k;
  }
  out[0] = static_cast<float>(r), out[1] = static_cast<float>(g), out[2] = static_cast<float>(b);
}

void zone_colour(site::PlaceKind kind) {
  switch (kind) {
    case site::PlaceKind::kLoadingSite:
      glColor3f(0.95f, 0.8f, 0.1f);
      break;
    case site::PlaceKind::kDumpingSite:
      glColor3f(0.85f, 0.2f, 0.15f);
      break;
    case site::PlaceKind::kMound:
    case site::PlaceKind::kExcavationPoint:
      glColor3f(0.3f, 0.2f, 0.1f);
      break;
    default:
      glColor3f(0.15f, 0.35f, 0.75f);
  }
}

// A box of soil (a heap in a bucket or bed) in the current frame.
void soil_box(double cx, double cy, double cz, double sx, double sy, double sz) {
  glColor3f(0.6f, 0.45f, 0.28f);
  const double x0 = cx - sx / 2, x1 = cx + sx / 2, y0 = cy - sy / 2, y1 = cy + sy / 2,
               z0 = cz - sz / 2, z1 = cz + sz / 2;
  glBegin(GL_QUADS);
  glNormal3d(0, 0, 1);
  glVertex3d(x0, y0, z1), glVertex3d(x1, y0, z1), glVertex3d(x1, y1, z1), glVertex3d(x0, y1, z1);
  glNormal3d(1, 0, 0);
  glVertex3d(x1, y0, z0), glVertex3d(x1, y1, z0), glVertex3d(x1, y1, z1), glVertex3d(x1, y0, z1);
  glNormal3d(-1, 0, 0);
  glVertex3d(x0, y0, z0), glVertex3d(x0, y0, z1), glVertex3d(x0, y1, z1), glVertex3d(x0, y1, z0);
  glNormal3d(0, 1, 0);
  glVertex3d(x0, y1, z0), glVertex3d(x0, y1, z1), glVertex3d(x1, y1, z1), glVertex3d(x1, y1, z0);
  glNormal3d(0, -1, 0);
  glVertex3d(x0, y0, z0), glVertex3d(x1, y0, z0), glVertex3d(x1, y0, z1), glVertex3d(x0, y0, z1);
  glEnd();
}

// `text` centred over the site point (x, y, z), in the font of label_font.hpp at
// `kScale` times its size, light on a dark shadow so that it reads on any ground.
template <int kScale>
void draw_label(const std::string& text, double x, double y, double z) {
  constexpr int kWidth = 5 * kScale, kHeight = 7 * kScale, kAdvance = 6 * kScale;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float shade[2][3] = {{0.1f, 0.1f, 0.1f}, {1.0f, 1.0f, 0.95f}};
  for (int pass = 0; pass < 2; ++pass) {
    glColor3fv(shade[pass]);  // taken by the raster position
    glRasterPos3d(x, y, z);
    GLboolean visible = GL_FALSE;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &visible);
    if (!visible) return;
    const float half = static_cast<float>(text.size() * kAdvance) / 2;
    glBitmap(0, 0, 0, 0, -half + (pass == 0 ? 1.0f : 0.0f), pass == 0 ? -1.0f : 0.0f, nullptr);
    for (const char c : text) {
      std::uint8_t bits[kHeight][2] = {};
      if (const auto* g = glyph(c)) {
        for (int row = 0; row < 7; ++row) {
          for (int col = 0; col < 5; ++col) {
            if (!(((*g)[static_cast<std::size_t>(row)] >> (4 - col)) & 1)) continue;
            for (int dy = 0; dy < kScale; ++dy) {
              for (int dx = 0; dx < kScale; ++dx) {
                const int r = kHeight - 1 - (row * kScale + dy), b = col * kScale + dx;
                bits[r][b / 8] = static_cast<std::uint8_t>(bits[r][b / 8] | (0x80 >> (b % 8)));
              }
            }
          }
        }
      }
      glBitmap(kWidth, kHeight, 0, 0, kAdvance, 0, &bits[0][0]);
    }
  }
}

// The mean of a zone's corners, on the datum.
Vec3d zone_centre(const site::Place& p) {
  Vec3d c;
  for (const site::Point2& q : p.zone) c.x += q.x / p.zone.size(), c.y += q.y / p.zone.size();
  return c;
}

void draw_mesh(const TriangleMesh& mesh) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  glColorPointer(3, GL_FLOAT, 0, mesh.colours.data());
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.vertices()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

}  // namespace

SiteRenderer::SiteRenderer(const site::Site& site, const rehearsal::Replay& replay,
                           const std::filesystem::path& root)
    : site_(site), replay_(replay) {
  for (const site::Machine& m : site.machines) {
    Machine out;
    out.id = m.id;
    out.excavator = m.type == site::MachineType::kExcavator;
    const std::filesystem::path urdf = root / m.urdf;
    out.chain = out.excavator ? twin::load_excavator(urdf).chain : twin::load_carrier(urdf).chain;
    out.meshes = load_machine_meshes(root / "assets" / "meshes" / urdf.stem(), out.chain);
    for (const std::string& link : out.meshes.from_boxes) boxed_.push_back(m.id + "/" + link);
    machines_.push_back(std::move(out));
  }
  // Two triangles per coarse cell, between the cells' centres.
  for (int j = 0; j + 1 < replay_.ny; ++j) {
    for (int i = 0; i + 1 < replay_.nx; ++i) {
      const unsigned a = static_cast<unsigned>(j * replay_.nx + i), b = a + 1,
                     c = a + static_cast<unsigned>(replay_.nx), d = c + 1;
      terrain_indices_.insert(terrain_indices_.end(), {a, b, d, a, d, c});
    }
  }
}

SiteRenderer::~SiteRenderer() = default;

double SiteRenderer::ground_at(const std::vector<float>& h, double x, double y) const {
  const int i = std::clamp(static_cast<int>((x - replay_.x0) / replay_.cell_m), 0, replay_.nx - 1);
  const int j = std::clamp(static_cast<int>((y - replay_.y0) / replay_.cell_m), 0, replay_.ny - 1);
  return h[static_cast<std::size_t>(j * replay_.nx + i)];
}

Camera SiteRenderer::camera(const std::string& name, double time) const {
  // The work happens in the places: the overview frames their zones, not the ground's
  // whole extent.
  SceneBounds b{1e18, 1e18, -1e18, -1e18, std::nullopt};
  for (const site::Place& p : site_.places) {
    for (const site::Point2& q : p.zone) {
      b.x0 = std::min(b.x0, q.x), b.y0 = std::min(b.y0, q.y);
      b.x1 = std::max(b.x1, q.x), b.y1 = std::max(b.y1, q.y);
    }
  }
  if (b.x0 > b.x1) {
    b = {replay_.x0, replay_.y0, replay_.x0 + replay_.nx * replay_.cell_m,
         replay_.y0 + replay_.ny * replay_.cell_m, std::nullopt};
  } else {
    const double margin = 0.1 * std::max(b.x1 - b.x0, b.y1 - b.y0) + 3;
    b.x0 -= margin, b.y0 -= margin, b.x1 += margin, b.y1 += margin;
  }
  for (const site::Place& p : site_.places) {
    if (p.kind == site::PlaceKind::kLoadingSite && !p.zone.empty() && !b.loading)
      b.loading = zone_centre(p);
  }
  std::optional<Vec3d> focus;
  double yaw = 0;
  if (name.rfind("follow:", 0) == 0) {
    const std::string id = name.substr(7);
    if (replay_.poses.count(id)) {
      const rehearsal::PoseSample p = replay_.pose_at(id, time);
      focus = Vec3d{p.x, p.y, p.z + 1.5};
      yaw = p.yaw;
    }
  } else if (name.rfind("place:", 0) == 0) {
    if (const site::Place* p = site_.find_place(name.substr(6)); p && !p->zone.empty())
      focus = zone_centre(*p);
  }
  const std::optional<Camera> c = preset_camera(name, b, focus, yaw);
  if (!c) {
    std::string machines;
    for (const Machine& m : machines_) machines += (machines.empty() ? "" : ", ") + m.id;
    throw std::invalid_argument("unknown camera '" + name +
                                "': use overview, loading, top, follow:<machine> (" + machines +
                                ") or place:<place>");
  }
  return *c;
}

void SiteRenderer::draw_terrain(const std::vector<float>& h) {
  const std::size_t n = h.size();
  std::vector<float> pos(3 * n), nor(3 * n), col(3 * n);
  const double cell = replay_.cell_m;
  for (int j = 0; j < replay_.ny; ++j) {
    for (int i = 0; i < replay_.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * replay_.nx + i);
      const auto at = [&](int a, int b) {
        a = std::clamp(a, 0, replay_.nx - 1), b = std::clamp(b, 0, replay_.ny - 1);
        return static_cast<double>(h[static_cast<std::size_t>(b * replay_.nx + a)]);
      };
      pos[3 * k] = static_cast<float>(replay_.x0 + (i + 0.5) * cell);
      pos[3 * k + 1] = static_cast<float>(replay_.y0 + (j + 0.5) * cell);
      pos[3 * k + 2] = h[k];
      const double dx = (at(i + 1, j) - at(i - 1, j)) / (2 * cell),
                   dy = (at(i, j + 1) - at(i, j - 1)) / (2 * cell);
      const double len = std::sqrt(dx * dx + dy * dy + 1);
      nor[3 * k] = static_cast<float>(-dx / len);
      nor[3 * k + 1] = static_cast<float>(-dy / len);
      nor[3 * k + 2] = static_cast<float>(1 / len);
      ground_colour(h[k], h[k] - replay_.initial[k], &col[3 * k]);
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos.data());
  glNormalPointer(GL_FLOAT, 0, nor.data());
  glColorPointer(3, GL_FLOAT, 0, col.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(terrain_indices_.size()), GL_UNSIGNED_INT,
                 terrain_indices_.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void SiteRenderer::draw_zones(const std::vector<float>& h) {
  glDisable(GL_LIGHTING);
  glLineWidth(3);
  for (const site::Place& p : site_.places) {
    if (p.zone.size() < 2) continue;
    zone_colour(p.kind);
    glBegin(GL_LINE_LOOP);
    for (const site::Point2& q : p.zone) glVertex3d(q.x, q.y, ground_at(h, q.x, q.y) + 0.08);
    glEnd();
  }
  // Names over each zone's near edge (its lowest y), where a machine standing in it
  // hides them least.
  for (const site::Place& p : site_.places) {
    if (p.zone.empty()) continue;
    double cx = 0, low = p.zone.front().y;
    for (const site::Point2& q : p.zone) cx += q.x / p.zone.size(), low = std::min(low, q.y);
    // Twice the font's size on frames large enough for it.
    if (large_labels_) {
      draw_label<2>(p.name, cx, low, ground_at(h, cx, low) + 0.3);
    } else {
      draw_label<1>(p.name, cx, low, ground_at(h, cx, low) + 0.3);
    }
  }
  glEnable(GL_LIGHTING);
}

void SiteRenderer::draw_machine(const Machine& m, const rehearsal::PoseSample& pose,
                                bool highlighted) {
  const std::map<std::string, double> joints = {{"swing_joint", pose.swing},
                                                {"boom_joint", pose.boom},
                                                {"arm_joint", pose.arm},
                                                {"bucket_joint", pose.bucket},
                                                {"vessel_joint", pose.vessel}};
  const std::map<std::string, Mat4> frames =
      link_poses(m.chain, pose.x, pose.y, pose.z, pose.yaw, joints, pose.pitch, pose.roll);
  for (const auto& [link, mesh] : m.meshes.links) {
    const auto f = frames.find(link);
    if (f == frames.end()) continue;
    glPushMatrix();
    glMultMatrixd(f->second.data());
    draw_mesh(mesh);
    if (highlighted) {
      // Its edges in red over it, drawn through nothing in front of them.
      glDisable(GL_LIGHTING);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glLineWidth(2);
      glDisableClientState(GL_COLOR_ARRAY);
      glColor3f(0.9f, 0.05f, 0.05f);
      glEnableClientState(GL_VERTEX_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.vertices()));
      glDisableClientState(GL_VERTEX_ARRAY);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      glEnable(GL_LIGHTING);
    }
    // Soil it holds: a heap sized by its volume.
    if (link == "bucket" && pose.bucket_soil_m3 > 1e-3) {
      const double s = std::cbrt(pose.bucket_soil_m3);
      soil_box(0.8, 0, 0.05, 1.1 * s, 0.9 * s, 0.7 * s);
    }
    if (link == "vessel" && pose.bed_soil_m3 > 1e-3) {
      const double depth = std::min(0.85, pose.bed_soil_m3 / (3.4 * 1.9));
      soil_box(1.8, 0, depth / 2, 3.4, 1.9, depth);
    }
    glPopMatrix();
  }
}

void SiteRenderer::draw_sensors() {
  glDisable(GL_LIGHTING);
  for (const site::LidarSpec& s : site_.sensors) {
    if (!s.mount.empty()) continue;
    glColor3f(0.1f, 0.1f, 0.1f);
    glLineWidth(2);
    glBegin(GL_LINES);
    glVertex3d(s.x, s.y, 0);
    glVertex3d(s.x, s.y, s.z);
    glEnd();
    glColor3f(0.2f, 0.8f, 0.9f);
    glBegin(GL_LINE_LOOP);  // the range it sees on the ground
    for (int k = 0; k < 64; ++k) {
      const double a = 2 * M_PI * k / 64;
      glVertex3d(s.x + s.range_m * std::cos(a), s.y + s.range_m * std::sin(a), 0.1);
    }
    glEnd();
  }
  glEnable(GL_LIGHTING);
}

Image SiteRenderer::render(double time, const FrameOptions& o) {
  const Camera cam = camera(o.camera, time);
  if (!context_ || context_->width() != o.width || context_->height() != o.height) {
    context_.reset();
    context_ = std::make_unique<Offscreen>(o.width, o.height);
  } else {
    context_->make_current();
  }
  renderer_ = context_->describe();
  large_labels_ = o.width >= 960;
  glViewport(0, 0, o.width, o.height);
  glClearColor(0.80f, 0.87f, 0.94f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(cam.projection(static_cast<double>(o.width) / o.height).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(cam.view().data());
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat sun[4] = {0.35f, -0.45f, 0.82f, 0}, ambient[4] = {0.38f, 0.38f, 0.4f, 1},
                diffuse[4] = {0.75f, 0.75f, 0.72f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, sun);  // directional, in the site frame
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  const std::vector<float> heights = replay_.terrain_at(time);
  draw_terrain(heights);
  draw_zones(heights);
  for (const Machine& m : machines_) {
    if (!replay_.poses.count(m.id)) continue;
    const bool highlighted =
        std::find(o.highlight.begin(), o.highlight.end(), m.id) != o.highlight.end();
    draw_machine(m, replay_.pose_at(m.id, time), highlighted);
  }
  if (o.sensors) draw_sensors();
  return context_->read_image();
}

}  // namespace tandem::render
