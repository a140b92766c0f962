// The preview's render worker: one thread that runs the refinement steps (preview/passes.h) of
// the latest job and hands each finished step to the window's thread. A new job cancels the
// running step through RenderOptions::cancel (render() stops within one 16×16 tile per
// thread) and starts again from the coarse step.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/image.h"
#include "render/ray_counts.h"
#include "scene/scene.h"

namespace strahl {

struct MapSolids;

/// What to show: a scene (as loaded, with the command line's overrides) through a camera.
struct ViewJob {
    std::shared_ptr<const Scene> scene;
    Camera camera;
    bool thickness = false;  ///< the volume thickness map instead of the render
};

/// One finished refinement step.
struct Frame {
    Image image;  ///< linear RGB
    int step = 1, steps = 1;
    int width = 0, height = 0, samples = 1;  ///< what was rendered
    bool thickness = false;
    double max_thickness = 0.0;  ///< thickness: the scale bar's top
    RayCounts counts;
    double seconds = 0.0;
    std::string error;  ///< the step failed (out of memory, nothing to measure): no image

    bool last() const { return step == steps; }
};

/// The running step, for the title bar.
struct WorkerStatus {
    bool busy = false;
    int step = 0, steps = 0;
    double fraction = 0.0;  ///< of the running step
};

class ProgressiveRenderer {
public:
    /// `threads` render threads (the worker itself only waits); `on_frame` is called from the
    /// worker whenever a frame is ready (to wake the window's event loop).
    ProgressiveRenderer(int threads, std::function<void()> on_frame);
    /// Cancels the running step and joins the worker.
    ~ProgressiveRenderer();

    ProgressiveRenderer(const ProgressiveRenderer&) = delete;
    ProgressiveRenderer& operator=(const ProgressiveRenderer&) = delete;

    /// Replaces the job: the running step is cancelled, the new job starts from its first step.
    void start(ViewJob job);
    /// Cancels the running step and forgets the job (the window shows a finished image).
    void stop();
    /// The current job's oldest frame not yet taken, if any: every step arrives, in order, so
    /// a script that stops after step N gets exactly step N.
    std::optional<Frame> take_frame();
    WorkerStatus status() const;

private:
    void run();
    void run_job(const ViewJob& job, unsigned generation);
    /// Hands a frame over, unless a newer job has come in meanwhile.
    void post(Frame frame, unsigned generation);

    const int threads_;
    std::function<void()> on_frame_;

    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<ViewJob> pending_;
    unsigned generation_ = 0;  ///< counts start() calls; a frame of an older job is dropped
    std::deque<Frame> frames_;
    WorkerStatus status_;
    bool stop_ = false;
    std::atomic<bool> cancel_{false};
    std::atomic<double> fraction_{0.0};

    // Worker-only state: a copy of the job's scene to set camera and step sizes on, and the
    // thickness map's solids, both rebuilt only when the scene changes.
    std::shared_ptr<const Scene> source_;
    Scene working_;
    std::shared_ptr<const Scene> map_source_;
    std::unique_ptr<MapSolids> map_solids_;

    std::thread thread_;  ///< last: starts once everything above exists
};

/// The preview's render threads: all cores but the window's, at least one.
int preview_threads(int requested);

}  // namespace strahl
