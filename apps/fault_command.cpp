#include "fault_command.hpp"

#include <cstdio>

#include "args.hpp"
#include "command_specs.hpp"
#include "dynobs/faults/dataset_faults.hpp"
#include "dynobs/io/output_folder.hpp"
#include "dynobs/sim_io/sim_writer.hpp"

namespace dynobs::cli {

namespace {

/// The fault of KIND with the options that set its parameters (defaults: FaultConfig).
FaultConfig FaultFrom(const Args& args, const std::string& kind) {
    FaultConfig c;
    c.kind = ParseFaultKind(kind);
    c.seed = static_cast<std::uint64_t>(args.GetInt("seed", static_cast<int>(c.seed), 0));
    double& fraction = c.kind == FaultKind::kDuplicate ? c.duplicate_fraction : c.drop_fraction;
    fraction = args.GetDouble("fraction", fraction);
    c.burst_frames = args.GetInt("burst", c.burst_frames, 1);
    c.jitter_s = args.GetDouble("jitter", c.jitter_s);
    c.at_s = args.GetDouble("at", c.at_s);
    c.jump_m = args.GetDouble("jump", c.jump_m);
    c.baseline_scale = args.GetDouble("scale", c.baseline_scale);
    c.duration_s = args.GetDouble("duration", c.duration_s);
    c.gain = args.GetDouble("gain", c.gain);
    c.sides = args.Get("sides", c.sides);
    return c;
}

}  // namespace

int FaultCommand(int argc, char** argv) {
    const Args args = Parse(argc, argv, 2, FaultSpec());
    args.RequirePositional(2, "a DATASET folder and a KIND");
    if (!args.options.count("out")) throw UsageError("needs --out DIR");
    const FaultConfig config = FaultFrom(args, args.positional[1]);
    // An earlier dynobs dataset there is replaced (only its own entries); a folder that dynobs
    // did not write is refused or moved aside.
    const OutputFolder out(args.options.at("out"),
                           {"dynobs fault", args.Has("force"), SimulationEntries()});
    ReportMovedAside(out, "dynobs fault");
    const FaultReport report = WriteFaultedDataset(args.positional[0], out.path(), config);
    std::printf("%s: %s; %d frames written into %s\n", args.positional[1].c_str(),
                report.description.c_str(), report.faulted_frames, out.path().c_str());
    return 0;
}

}  // namespace dynobs::cli
