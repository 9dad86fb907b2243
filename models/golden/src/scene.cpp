#include "svp/golden/scene.h"
#include "svp/golden/error.h"
namespace svp {
// Placeholder until the generator lands (being written now).
Scene make_scene(const SceneOptions&) { throw Error("built-in scene not implemented yet"); }
RawScene make_raw_scene(const Scene&, const std::string&) { throw Error("built-in scene not implemented yet"); }
}  // namespace svp
