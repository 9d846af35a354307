#include "dynobs/io/sim_writer.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "dynobs/io/dataset.hpp"
#include "dynobs/io/errors.hpp"
#include "dynobs/io/poses.hpp"

namespace dynobs {

double WriteSimulation(const sim::Simulator& sim, const std::string& dir,
                       const ProgressCallback& progress) {
    DatasetWriter writer(dir, sim.camera());
    const std::filesystem::path gt_dir = std::filesystem::path(dir) / "gt";
    std::filesystem::create_directories(gt_dir);
    const std::string objects_path = (gt_dir / "objects.csv").string();
    std::ofstream objects(objects_path);
    if (!objects) throw InputError(objects_path + ": cannot create the ground-truth file");
    objects << "frame,time,id,class,x,y,z,vx,vy,visible_fraction,in_fov\n";
    PoseTrack gt_poses;
    double render_s = 0.0;
    for (int i = 0; i < sim.num_frames(); ++i) {
        const auto start = std::chrono::steady_clock::now();
        const sim::RenderedFrame f = sim.Render(i);
        render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        writer.Add(f.time_s, f.left, f.right, f.T_world_camera);
        gt_poses.poses.push_back({f.time_s, f.T_world_camera});
        for (const sim::AgentState& a : f.agents) {
            char row[256];
            std::snprintf(row, sizeof row, "%d,%.6f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%d\n", i,
                          f.time_s, a.id, a.kind.c_str(), a.position.x(), a.position.y(),
                          a.position.z(), a.velocity.x(), a.velocity.y(), a.visible_fraction,
                          a.in_fov ? 1 : 0);
            objects << row;
        }
        if (progress) progress(i + 1, sim.num_frames());
    }
    writer.Finish();
    WritePoses((gt_dir / "poses_gt.txt").string(), gt_poses);
    return render_s > 0.0 ? sim.num_frames() / render_s : 0.0;
}

}  // namespace dynobs
