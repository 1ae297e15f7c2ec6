#pragma once
// The object's mesh for a state, built again only when the parameters it is made from change
// (core::meshParams): the window's probe and the headless figures ask it for every frame.
#include "core/Mesh.h"
#include "core/SceneState.h"

#include <optional>

namespace lightlab::core {

class MeshCache {
public:
    const Mesh& get(const SceneState& state) {
        const MeshParams params = meshParams(state);
        if (!mMesh || !(mParams == params)) {
            mMesh = makeObjectMesh(params);
            mParams = params;
        }
        return *mMesh;
    }

private:
    std::optional<Mesh> mMesh;
    MeshParams mParams;
};

}  // namespace lightlab::core
