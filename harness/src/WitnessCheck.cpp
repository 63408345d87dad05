// The feasibility oracle's checks (FeasibilityOracle.h): a flight against the UAV's limits and the movers' true
// motion, by this file's own sampling bound and by the simulator itself.
#include <cmath>
#include <string>

#include "OracleGeometry.h"
#include "bgonav/dwa/LocalPlanner.h"
#include "bgonav/harness/FeasibilityOracle.h"
#include "bgonav/harness/Simulation.h"

namespace bgonav::harness
{
    namespace oracle
    {
        UavLimits UavLimits::of(const SimScenario &scenario, double timeLimit)
        {
            const dwa::Config c = makeLocalConfig(scenario);
            const double dt = scenario.sim.dt;
            return {scenario.scenario.uavRadius, c.max_speed, c.max_yaw_rate, c.max_accel, c.effectiveBrakeDecel(),
                    c.max_yaw_accel, dt, scenario.sim.goalTolerance, long(std::ceil(timeLimit / dt - 1e-9))};
        }

        ObstacleField::ObstacleField(const World &world, std::vector<MovingObstacle> movers, double radius)
          : world_(world), movers_(std::move(movers)), radius_(radius), directBoxes_(world.obstacles().size() <= 32)
        {
            for (const MovingObstacle &o : movers_)
                moverSpeed_ = std::max(moverSpeed_, o.speed);
        }

        double ObstacleField::staticClearance(const Eigen::Vector2d &p) const
        {
            if (!directBoxes_)
                return world_.distance(Eigen::Vector3d(p.x(), p.y(), 0.0)) - radius_;
            double best = std::numeric_limits<double>::infinity();
            for (const Box &b : world_.obstacles())
                best = std::min(best, pointRectangleDistance(p, b.min.head<2>(), b.max.head<2>()));
            return best - radius_;
        }

        double ObstacleField::moverClearance(const Eigen::Vector2d &p, double t) const
        {
            double best = std::numeric_limits<double>::infinity();
            for (const MovingObstacle &o : movers_)
            {
                const Eigen::Vector2d c = o.centre(t), h = o.halfExtents();
                best = std::min(best, pointRectangleDistance(p, c - h, c + h));
            }
            return best - radius_;
        }

        bool ObstacleField::inside(const Eigen::Vector2d &p) const
        {
            const Bounds &b = world_.bounds();
            return p.x() >= b.min.x() && p.y() >= b.min.y() && p.x() <= b.max.x() && p.y() <= b.max.y();
        }

        StepClearance stepClearance(const ObstacleField &field, const Pose2 &from, double v, double w, double t0,
                                    double dt, int samples)
        {
            // Between two samples delta apart the disc moves at most v delta and a mover at most its speed times
            // delta; every instant is within delta / 2 of a sample, and distance is 1-Lipschitz.
            const double delta = dt / samples;
            const double staticBound = 0.5 * v * delta, moverBound = 0.5 * (v + field.moverSpeed()) * delta;
            StepClearance out{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false};
            for (int i = 0; i <= samples; ++i)
            {
                const Pose2 pose = integrateUnicycle(from, v, w, i * delta);
                const Eigen::Vector2d p = pose.position();
                const double s = field.staticClearance(p), m = field.moverClearance(p, t0 + i * delta);
                out.sampled = std::min({out.sampled, s, m});
                out.certified = std::min({out.certified, s - staticBound, m - moverBound});
                out.outside = out.outside || !field.inside(p);
            }
            return out;
        }

        namespace
        {
            // Plays back the commands of a flight, one per control step.
            class PlaybackController : public dwa::LocalPlanner
            {
            public:
                PlaybackController(const dwa::Config &config, const ClearanceSource &statics,
                                   const std::vector<TrajectorySample> &flight)
                  : LocalPlanner(config, statics), flight_(flight)
                {
                }
                std::string name() const override { return "playback"; }
                void reset() override
                {
                    LocalPlanner::reset();
                    next_ = 1;
                }
                dwa::ControlOutput step(const dwa::UavState &, const std::vector<dwa::PerceivedObstacle> &) override
                {
                    dwa::ControlOutput out;
                    if (next_ < flight_.size())
                    {
                        out.v = out.targetV = flight_[next_].v;
                        out.w = out.targetW = flight_[next_].w;
                        ++next_;
                    }
                    return out;
                }

            private:
                const std::vector<TrajectorySample> &flight_;
                std::size_t next_{1};
            };
        }  // namespace

        bool simulatorAccepts(const SimScenario &scenario, const World &world, std::uint64_t seed,
                              const std::vector<TrajectorySample> &flight)
        {
            PlaybackController controller(makeLocalConfig(scenario), world, flight);
            const Simulation simulation(scenario, world);
            const Eigen::Vector2d goal = scenario.scenario.goal.head<2>();
            const RunResult r = simulation.run(controller, {}, {goal}, seed);
            return r.success && r.collisions == 0 && r.steps + 1 == int(flight.size());
        }
    }  // namespace oracle

    std::string feasibilityName(Feasibility feasibility)
    {
        return feasibility == Feasibility::Solvable ? "solvable" : "no_witness_found";
    }

    double oracleTimeLimit(const SimScenario &scenario)
    {
        const World empty(2, scenario.scenario.bounds, {});
        const Simulation simulation(scenario, empty);
        const double straight = (scenario.scenario.goal - scenario.scenario.start).head<2>().norm();
        return simulation.timeLimit(straight, makeLocalConfig(scenario).max_speed);
    }

    namespace
    {
        // The command of sample k against the limits from sample k - 1; "" when within them.
        std::string commandProblem(const oracle::UavLimits &u, const TrajectorySample &a, const TrajectorySample &b)
        {
            constexpr double eps = 1e-9;
            if (b.v < -eps || b.v > u.maxSpeed + eps)
                return "speed outside [0, max_speed]";
            if (std::abs(b.w) > u.maxYawRate + eps)
                return "yaw rate beyond max_yaw_rate";
            if (b.v - a.v > u.maxAccel * u.dt + eps || a.v - b.v > u.brakeDecel * u.dt + eps)
                return "speed change beyond the acceleration limits";
            if (std::abs(b.w - a.w) > u.maxYawAccel * u.dt + eps)
                return "yaw rate change beyond max_yaw_accel";
            if (std::abs(b.t - a.t - u.dt) > 1e-9)
                return "samples not one sim.dt apart";
            const Pose2 p = integrateUnicycle({a.x, a.y, a.heading}, b.v, b.w, u.dt);
            if (std::hypot(p.x - b.x, p.y - b.y) > 1e-6 || std::abs(p.heading - b.heading) > 1e-6)
                return "pose is not the unicycle arc of its command";
            return "";
        }
    }  // namespace

    WitnessCheck checkWitness(const SimScenario &scenario, const World &world,
                              const std::vector<MovingObstacle> &movers, const std::vector<TrajectorySample> &flight)
    {
        WitnessCheck out;
        const oracle::UavLimits u = oracle::UavLimits::of(scenario, oracleTimeLimit(scenario));
        if (flight.empty())
            return out.problem = "empty flight", out;
        const TrajectorySample &s = flight.front();
        if (s.t != 0.0 || s.v != 0.0 || s.w != 0.0 ||
            (Eigen::Vector2d(s.x, s.y) - scenario.scenario.start.head<2>()).norm() > 1e-9 ||
            std::abs(s.heading - scenario.startHeading()) > 1e-9)
            return out.problem = "does not begin at the start, at rest, with the start heading", out;
        for (std::size_t k = 1; k < flight.size(); ++k)
        {
            const std::string problem = commandProblem(u, flight[k - 1], flight[k]);
            if (!problem.empty())
                return out.problem = "step " + std::to_string(k) + ": " + problem, out;
        }
        const oracle::ObstacleField field(world, movers, u.radius);
        for (const TrajectorySample &p : flight)
            if (!field.inside({p.x, p.y}))
                return out.problem = "leaves the bounds at t = " + std::to_string(p.t), out;
        const FlightClearance c = flightClearance(scenario, world, movers, flight);
        out.minClearance = c.minClearance;
        if (!c.certainlyFree)
            return out.problem = "clearance not certainly positive (least sampled " + std::to_string(c.minClearance) + " m)", out;
        const TrajectorySample &last = flight.back();
        if ((Eigen::Vector2d(last.x, last.y) - scenario.scenario.goal.head<2>()).norm() > u.goalTolerance)
            return out.problem = "ends outside the goal tolerance", out;
        if (long(flight.size()) - 1 > u.maxSteps)
            return out.problem = "ends after the time limit", out;
        out.valid = true;
        return out;
    }

    FlightClearance flightClearance(const SimScenario &scenario, const World &world,
                                    const std::vector<MovingObstacle> &movers,
                                    const std::vector<TrajectorySample> &flight)
    {
        const oracle::ObstacleField field(world, movers, scenario.scenario.uavRadius);
        FlightClearance out{std::numeric_limits<double>::infinity(), true, false};
        for (std::size_t k = 1; k < flight.size(); ++k)
        {
            const TrajectorySample &a = flight[k - 1], &b = flight[k];
            const oracle::StepClearance c = oracle::stepClearance(field, {a.x, a.y, a.heading}, b.v, b.w, a.t, b.t - a.t, 20);
            out.minClearance = std::min(out.minClearance, c.sampled);
            out.certainlyFree = out.certainlyFree && c.certified > 0.0;
        }
        if (flight.size() == 1)
            out.minClearance = std::min(field.staticClearance({flight[0].x, flight[0].y}),
                                        field.moverClearance({flight[0].x, flight[0].y}, flight[0].t));
        out.contact = out.minClearance <= 0.0;
        out.certainlyFree = out.certainlyFree && !out.contact;
        return out;
    }
}  // namespace bgonav::harness
