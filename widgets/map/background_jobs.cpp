#include "map/background_jobs.hpp"

#include <utility>

#include <QMetaObject>

namespace offroad::mapview {

BackgroundJobs::BackgroundJobs(QObject* receiver, int threads, bool keep_threads)
    : receiver_(receiver) {
    pool_.setMaxThreadCount(threads);
    if (keep_threads) pool_.setExpiryTimeout(-1);
}

BackgroundJobs::~BackgroundJobs() {
    clearAndWait();
}

void BackgroundJobs::run(std::function<void()> work, std::function<void()> done) {
    {
        const std::lock_guard lock(mutex_);
        jobs_.push_back(Job{std::move(work), std::move(done)});
    }
    // One pool task per job; each takes the oldest job left (none after a clear). The task
    // captures only this, which std::function keeps inline and Qt's code copies: no state of
    // ours crosses the threads outside mutex_.
    pool_.start([this] { runNext(); });
}

void BackgroundJobs::runNext() {
    Job job;
    {
        const std::lock_guard lock(mutex_);
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
    }
    job.work();
    post(std::move(job.done));
}

void BackgroundJobs::post(std::function<void()> fn) {
    {
        const std::lock_guard lock(mutex_);
        deliveries_.push_back(std::move(fn));
    }
    QMetaObject::invokeMethod(this, "deliver", Qt::QueuedConnection);
}

void BackgroundJobs::clear() {
    pool_.clear();  // tasks not started; a started one finds no job and returns
    std::deque<Job> dropped;
    {
        const std::lock_guard lock(mutex_);
        dropped.swap(jobs_);
    }
}  // the dropped jobs' captures are freed here, outside the lock

void BackgroundJobs::clearAndWait() {
    clear();
    pool_.waitForDone();
}

void BackgroundJobs::deliver() {
    // One at a time, oldest first: a call that processes events (and so a nested deliver) does
    // not overtake the ones queued before it.
    for (;;) {
        std::function<void()> call;
        {
            const std::lock_guard lock(mutex_);
            if (deliveries_.empty()) return;
            call = std::move(deliveries_.front());
            deliveries_.pop_front();
        }
        if (receiver_) call();
    }
}

}  // namespace offroad::mapview
