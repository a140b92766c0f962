// The worker loop: take the latest job, run its steps, drop whatever a newer job overtook.
#include "preview/progressive.h"

#include <algorithm>
#include <exception>
#include <new>

#include "core/parallel.h"
#include "preview/passes.h"
#include "preview/thickness_view.h"
#include "render/render.h"

namespace strahl {

int preview_threads(int requested) {
    if (requested > 0) return requested;
    return std::max(1, worker_count(0) - 1);
}

ProgressiveRenderer::ProgressiveRenderer(int threads, std::function<void()> on_frame)
    : threads_(threads), on_frame_(std::move(on_frame)), thread_([this] { run(); }) {}

ProgressiveRenderer::~ProgressiveRenderer() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        cancel_ = true;
    }
    wake_.notify_one();
    thread_.join();
}

void ProgressiveRenderer::start(ViewJob job) {
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(job);
        ++generation_;
        frames_.clear();
        status_ = {true, 0, 0, 0.0};
        // Set under the lock the worker takes a job with, so a job taken after this still
        // starts uncancelled and a step already running is always stopped.
        cancel_ = true;
    }
    wake_.notify_one();
}

void ProgressiveRenderer::stop() {
    std::lock_guard lock(mutex_);
    pending_.reset();
    ++generation_;
    frames_.clear();
    status_ = {};
    cancel_ = true;
}

std::optional<Frame> ProgressiveRenderer::take_frame() {
    std::lock_guard lock(mutex_);
    if (frames_.empty()) return std::nullopt;
    Frame f = std::move(frames_.front());
    frames_.pop_front();
    return f;
}

WorkerStatus ProgressiveRenderer::status() const {
    std::lock_guard lock(mutex_);
    WorkerStatus s = status_;
    s.fraction = fraction_.load();
    return s;
}

void ProgressiveRenderer::run() {
    for (;;) {
        ViewJob job;
        unsigned generation = 0;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_; });
            if (stop_) return;
            job = std::move(*pending_);
            pending_.reset();
            generation = generation_;
            cancel_ = false;
        }
        run_job(job, generation);
        std::lock_guard lock(mutex_);
        if (generation == generation_) status_.busy = false;
    }
}

void ProgressiveRenderer::run_job(const ViewJob& job, unsigned generation) {
    if (job.scene != source_) {
        working_ = *job.scene;
        source_ = job.scene;
    }
    working_.camera = job.camera;
    const ImageSettings& full = job.scene->image;
    std::vector<Pass> passes = job.thickness ? map_passes(full) : render_passes(full);
    const int steps = static_cast<int>(passes.size());
    for (int i = 0; i < steps; ++i) {
        const Pass& pass = passes[static_cast<size_t>(i)];
        {
            std::lock_guard lock(mutex_);
            if (generation != generation_) return;
            status_ = {true, i + 1, steps, 0.0};
            fraction_ = 0.0;
        }
        Frame frame;
        frame.step = i + 1;
        frame.steps = steps;
        frame.width = pass.width;
        frame.height = pass.height;
        frame.samples = pass.samples;
        frame.thickness = job.thickness;
        try {
            if (job.thickness) {
                // Casting the map cannot be cancelled, but its coarse step is quick and a full
                // step costs about one ray per pixel.
                if (job.scene != map_source_) {
                    map_solids_ = std::make_unique<MapSolids>(map_solids(*job.scene));
                    map_source_ = job.scene;
                }
                if (map_solids_->scene.primitives.empty()) {
                    frame.error = "no bounded solid to measure: the thickness map shows nothing";
                    post(std::move(frame), generation);
                    return;
                }
                ThicknessPicture p =
                    thickness_picture(*map_solids_, job.camera, pass.width, pass.height, threads_);
                frame.image = std::move(p.image);
                frame.max_thickness = p.max;
            } else {
                working_.image.width = pass.width;
                working_.image.height = pass.height;
                working_.image.samples = pass.samples;
                RenderOptions options;
                options.threads = threads_;
                options.cancel = &cancel_;
                options.on_progress = [this](double f) { fraction_ = f; };
                RenderResult result = render(working_, options);
                if (result.cancelled) return;
                frame.image = std::move(result.image);
                frame.counts = result.counts;
                frame.seconds = result.seconds;
            }
        } catch (const std::bad_alloc&) {
            frame.error = "out of memory";
        } catch (const std::exception& e) {
            frame.error = e.what();
        }
        bool failed = !frame.error.empty();
        post(std::move(frame), generation);
        if (failed) return;
    }
}

void ProgressiveRenderer::post(Frame frame, unsigned generation) {
    {
        std::lock_guard lock(mutex_);
        if (generation != generation_) return;
        frames_.push_back(std::move(frame));
    }
    if (on_frame_) on_frame_();
}

}  // namespace strahl
