#include "gui/plan_worker.hpp"

#include <QMetaObject>

namespace offroad::gui {

PlanWorker::PlanWorker() {
    pool_.setMaxThreadCount(1);
    pool_.setExpiryTimeout(-1);  // keep the thread: PROJ/GDAL per-thread contexts stay warm
}

PlanWorker::~PlanWorker() { pool_.waitForDone(); }

void PlanWorker::run(QObject* receiver, std::function<void()> work, std::function<void()> done) {
    QPointer<QObject> guard(receiver);
    pool_.start([guard, work = std::move(work), done = std::move(done)]() mutable {
        work();
        if (guard) QMetaObject::invokeMethod(guard.data(), std::move(done), Qt::QueuedConnection);
    });
}

void PlanWorker::wait() { pool_.waitForDone(); }

}  // namespace offroad::gui
