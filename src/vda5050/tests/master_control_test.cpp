#include <gtest/gtest.h>

#include "control/controller.hpp"
#include "control/simulator.hpp"
#include "vda5050/master_control.hpp"
#include "vda5050/memory_link.hpp"
#include "vda5050/memory_run.hpp"
#include "vda5050/topics.hpp"

namespace agvroute::vda5050 {
namespace {

MasterConfig master_config() {
  MasterConfig c;
  c.manufacturer = "agvroute-sim";
  c.stale_ms = 90'000;
  c.resync_ms = 12'000;
  return c;
}

TEST(Vda5050MasterControl, DrivesAFleetWithoutCollisionsAndCompletesTasks) {
  const Plant plant = Plant::default_plant();
  FleetSimConfig fleet;
  fleet.agvs = 10;
  const MemoryRunResult r = run_in_memory(plant, master_config(), fleet, 150);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.invalid_messages, 0);
  EXPECT_EQ(r.master.ignored, 0);
  EXPECT_EQ(r.master.rejections, 0);
  // As many tasks as the simulator completes with the same controller, tasks and seed, near enough.
  SimulationConfig sim;
  sim.agvs = 10;
  sim.iterations = 150;
  sim.task_swaps = false;  // the master control hands tasks out first come and never swaps them
  sim.dispatch = TaskDispatch::first_come;
  auto controller = make_controller("greedy", {});
  const SimulationResult reference = simulate(plant, *controller, sim);
  EXPECT_GT(r.master.completed_tasks, 0);
  EXPECT_GE(r.master.completed_tasks, reference.completed_tasks * 8 / 10)
      << "simulate completes " << reference.completed_tasks;
  // Every AGV moved.
  for (int i = 0; i < fleet.agvs; ++i) {
    bool moved = false;
    for (const auto& at : r.positions) moved |= at[i] != r.positions.front()[i];
    EXPECT_TRUE(moved) << "AGV " << i;
  }
}

TEST(Vda5050MasterControl, StaysCollisionFreeUnderDelaysBreakdownsAndALostAgv) {
  const Plant plant = Plant::default_plant();
  FleetSimConfig fleet;
  fleet.agvs = 12;
  fleet.faults.delay_prob = 0.05;
  fleet.faults.scheduled_breakdowns.push_back({40, 3, 60});
  const MemoryRunResult r = run_in_memory(plant, master_config(), fleet, 150, 5, 90);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.invalid_messages, 0);
  EXPECT_FALSE(r.faults.delays.empty());
  EXPECT_GT(r.master.completed_tasks, 0);
  // The lost AGV stays where it was; the broken one moves again after its repair.
  for (std::size_t t = 91; t < r.positions.size(); ++t) EXPECT_EQ(r.positions[t][5], r.positions[91][5]);
  for (std::size_t t = 41; t < 100; ++t) EXPECT_EQ(r.positions[t][3], r.positions[40][3]);
  bool moved_after = false;
  for (std::size_t t = 101; t < r.positions.size(); ++t) moved_after |= r.positions[t][3] != r.positions[100][3];
  EXPECT_TRUE(moved_after);
}

TEST(Vda5050MasterControl, IgnoresHostileMessagesAndKeepsGoing) {
  const Plant plant = Plant::default_plant();
  MemoryHub hub;
  auto link = hub.connect();
  auto intruder = hub.connect();
  MasterControl master(plant, master_config(), *link);
  std::vector<std::string> warnings;
  master.on_warning = [&](const std::string& w) { warnings.push_back(w); };
  master.start();
  FleetSimConfig fc;
  fc.agvs = 2;
  FleetSim fleet(plant, fc);
  auto l0 = hub.connect(), l1 = hub.connect();
  fleet.attach({l0.get(), l1.get()});
  fleet.start();
  hub.deliver();
  const std::string state_topic = topic_name({"uagv", "agvroute-sim", "agv000", TopicKind::state});
  std::vector<Message> replay;
  for (const Message& m : link->take()) {
    EXPECT_TRUE(master.receive(m, 0));
    if (m.topic == state_topic) replay.push_back(m);
  }
  ASSERT_EQ(master.size(), 2);
  const long ignored_before = master.stats().ignored;
  const std::vector<Message> hostile = {
      {state_topic, "{not json"},
      {state_topic, "[]"},
      {state_topic, R"({"headerId":"x"})"},
      {state_topic, std::string(300 * 1024, ' ')},
      {"uagv/v2/agvroute-sim/agv000/order", "{}"},
      {"uagv/v2/other/agv000/state", replay.front().payload},
      {"uagv/v9/agvroute-sim/agv000/state", replay.front().payload},
      {"elsewhere", "{}"},
      replay.front(),  // replayed headerId
  };
  for (const Message& m : hostile) EXPECT_FALSE(master.receive(m, 1)) << m.topic << " " << m.payload.substr(0, 40);
  // An unknown AGV on a node that is not in the plant.
  nlohmann::json unknown = nlohmann::json::parse(replay.front().payload);
  unknown["serialNumber"] = "ghost";
  unknown["headerId"] = 99;
  unknown["lastNodeId"] = "no-such-node";
  EXPECT_FALSE(master.receive({"uagv/v2/agvroute-sim/ghost/state", unknown.dump()}, 1));
  EXPECT_EQ(master.stats().ignored - ignored_before, static_cast<long>(hostile.size()) + 1);
  EXPECT_EQ(static_cast<long>(warnings.size()), master.stats().ignored);
  EXPECT_EQ(master.size(), 2);
  master.period(2);
  EXPECT_GT(master.stats().messages_out, 0);
  (void)intruder;
}

}  // namespace
}  // namespace agvroute::vda5050

namespace agvroute::vda5050 {
namespace {

TEST(Vda5050MasterControl, TakesTasksFromATopicAndCompletesThem) {
  const Plant plant = Plant::default_plant();
  MemoryHub hub;
  auto link = hub.connect();
  auto client = hub.connect();
  MasterConfig config = master_config();
  config.task_topic = "tasks";
  MasterControl master(plant, config, *link);
  master.start();
  FleetSimConfig fc;
  fc.agvs = 2;
  FleetSim fleet(plant, fc);
  auto l0 = hub.connect(), l1 = hub.connect();
  fleet.attach({l0.get(), l1.get()});
  fleet.start();
  const std::string a = plant.id_text(plant.stations()[0]), b = plant.id_text(plant.stations()[3]);
  client->publish("tasks", nlohmann::json{{"pickup", a}, {"dropoff", b}, {"id", 7}}.dump());
  client->publish("tasks", R"({"pickup": "no-such-station", "dropoff": 1})");
  long now = 0;
  for (int step = 0; step < 300 && master.stats().completed_tasks < 1; ++step) {
    for (int r = 0; r < 20 && hub.deliver() > 0; ++r) {
      for (const Message& m : link->take()) master.receive(m, now);
      master.release(now);
      fleet.receive();
    }
    if (step % 3 == 0) master.period(now);
    fleet.step();
    now += 2000;
  }
  EXPECT_EQ(master.stats().completed_tasks, 1);
  EXPECT_EQ(master.stats().assigned_tasks, 1);  // the bad one was ignored, nothing else came
  EXPECT_EQ(master.stats().ignored, 1);
  // Paused, nobody moves; resumed, they take orders again.
  master.pause_fleet(true);
  for (int r = 0; r < 5 && hub.deliver() > 0; ++r) fleet.receive();
  EXPECT_TRUE(fleet.agv(0).paused());
  EXPECT_TRUE(fleet.agv(1).paused());
  master.pause_fleet(false);
  for (int r = 0; r < 5 && hub.deliver() > 0; ++r) fleet.receive();
  EXPECT_FALSE(fleet.agv(0).paused());
}

}  // namespace
}  // namespace agvroute::vda5050
