// Writes shellmuscle's default shoulder model (model.json and one OBJ per bone) into a directory
// and prints what it contains. The committed assets are regenerated with
//   shellmuscle-generate-default-model assets/default_model
// from the repository root; tests/bodies/DefaultModelTest.cpp checks that they match.

#include <shellmuscle/Error.h>
#include <shellmuscle/bodies/model/ModelJson.h>
#include "support/DefaultModelGenerator.h"

#include "ExampleCommandLine.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

int main(int argc, char** argv) {
    std::string directory = "default_model";
    const int status = shellmuscle::examples::parseCommandLine(
        argc, argv, "shellmuscle-generate-default-model",
        "Writes model.json and <bone>.obj of the default right-shoulder model into a folder and "
        "prints a summary (see README.md).",
        [&](CLI::App& app) {
            app.add_option("directory", directory, "output folder (created if missing)");
        });
    if (status >= 0)
        return status;
    return shellmuscle::examples::runGuarded("shellmuscle-generate-default-model", [&] {
        shellmuscle::examples::prepareOutputFolder("directory", directory);
        const auto start = std::chrono::steady_clock::now();
        const shellmuscle::DefaultModelGenerator generator;
        const shellmuscle::ShoulderModelDescription model = generator.calcDescription();
        shellmuscle::ModelJson::writeModelDirectory(model, directory);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        std::printf("%s written to %s in %.1f s\n", model.name.c_str(),
                    std::filesystem::absolute(directory).string().c_str(), seconds);
        std::printf("%-10s %9s %9s %9s %10s\n", "bone", "vertices", "triangles", "mass_kg",
                    "landmarks");
        for (const auto& b : model.bones)
            std::printf("%-10s %9d %9d %9.4f %10zu\n", b.name.c_str(), b.mesh.getNumVertices(),
                        b.mesh.getNumTriangles(), b.mass_kg, b.landmarks_B_m.size());
        for (const auto& l : model.ligaments)
            std::printf("ligament %-10s rest length %.1f mm, stiffness %.0f N/mm\n", l.name.c_str(),
                        1e3 * l.restLength_m, 1e-3 * l.stiffness_Npm);
        return 0;
    });
}
