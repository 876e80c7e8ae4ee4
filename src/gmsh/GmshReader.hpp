#pragma once
// Gmsh's C++ API behind a plain call (docs/gmsh.md): open a .geo (and mesh it in 3D) or a .msh,
// and copy its physical groups into a GmshMesh. Gmsh keeps global state and is not thread-safe:
// each call initializes Gmsh, reads one model and finalizes it, under one process-wide lock.
// Gmsh never prints (General.Terminal = 0); its errors become a koppla::Error naming the file.

#include "gmsh/GmshMesh.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace koppla::gmsh {

struct ReadOptions {
    // Numbers a .geo defines with DefineConstant[ NAME = {value, Name "Parameters/NAME"} ]:
    // set before the file is parsed. A name the .geo does not define is an error.
    std::vector<std::pair<std::string, double>> parameters;
    // Mesh.MeshSizeFactor for a .geo (> 0); unset keeps the file's own.
    std::optional<double> sizeFactor;
};

// Reads `path` (.geo: parsed and meshed in 3D; .msh: read) into a GmshMesh. A missing file,
// a file Gmsh cannot read or mesh, a parameter the .geo does not define or parameters for a .msh
// are koppla::Errors naming the file.
GmshMesh readGmsh(const std::filesystem::path& path, const ReadOptions& options = {});

// "NAME=VALUE" -> (NAME, VALUE); a koppla::Error for anything else.
std::pair<std::string, double> parseParameter(const std::string& text);

} // namespace koppla::gmsh
