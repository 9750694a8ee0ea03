// ibrrt host port — from a SceneDesc to an ibrrt::World<Dim> whose storage the host owns, plus
// the scene limits and source lines that the checks needing a World report against.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ibrrt/world.hpp"
#include "scene/scene.hpp"

namespace ibrrt::host {

// Host capacities: the largest scene the tool accepts. Storage is sized to the scene itself;
// these bound a hostile or mistaken file (100k boxes need ~20 MB of world storage).
inline constexpr int kMaxSceneObstacles = 100'000;
inline constexpr int kMaxSceneVertices = 1'000'000;  // all polygon/polyhedron points together
inline constexpr int kMaxPolytopeVertices = 1024;    // points of one polygon/polyhedron

// Where the parser found the scene-wide lines (0: the scene was not read from text). The World
// checks (start or goal in collision) report against these; SceneDesc keeps only shape lines.
struct SceneLines {
  int header = 0, dim = 0, bounds = 0, robot = 0, start = 0, goal = 0;
};

// parse_scene / load_scene of scene.hpp that also report the scene-wide lines.
bool parse_scene(const std::string& text, const std::string& name, SceneDesc& out,
                 SceneLines& lines, SceneError& err);
bool load_scene(const std::string& path_or_builtin, SceneDesc& out, SceneLines& lines,
                SceneError& err);

// A byte buffer aligned to ibrrt::kStorageAlignment, for World and planner storage.
class AlignedBuffer {
 public:
  AlignedBuffer() = default;
  explicit AlignedBuffer(std::size_t bytes) { resize(bytes); }
  void resize(std::size_t bytes);
  void* data() { return raw_.data() + offset_; }
  std::size_t size() const { return size_; }

 private:
  std::vector<std::byte> raw_;
  std::size_t offset_ = 0;
  std::size_t size_ = 0;
};

// A World whose storage is a host buffer sized at init. Not copyable or movable: the World
// points into the buffer.
template <int Dim>
class HostWorld : public World<Dim> {
 public:
  HostWorld() = default;
  HostWorld(const HostWorld&) = delete;
  HostWorld& operator=(const HostWorld&) = delete;

  [[nodiscard]] Status init(const Aabb<Dim>& bounds, const Robot<Dim>& robot,
                            std::int32_t max_obstacles, std::int32_t max_vertices);
  std::size_t storage_bytes() const { return storage_.size(); }

 private:
  AlignedBuffer storage_;
};

// Builds and finalizes world from scene (scene.dim must be Dim), then checks that start and goal
// are free. false and a FILE:LINE error (the shape's, start's or goal's line) otherwise.
template <int Dim>
bool build_world(const SceneDesc& scene, const SceneLines& lines, HostWorld<Dim>& world,
                 SceneError& err);

// The checks that need a World (build_world for scene.dim), with the world thrown away.
bool check_scene(const SceneDesc& scene, const SceneLines& lines, SceneError& err);

// Scene-to-library conversions.
template <int Dim>
Vec<Dim> to_vec(const double* p) {
  Vec<Dim> v;
  for (int i = 0; i < Dim; ++i) v[i] = static_cast<Scalar>(p[i]);
  return v;
}

}  // namespace ibrrt::host
