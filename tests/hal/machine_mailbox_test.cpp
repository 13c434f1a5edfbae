// A machine read from another thread through its mailbox: nothing reaches the machine
// until the owner's exchange(), statuses and state are those of the last exchange, and
// a thread hammering the mailbox while the owner exchanges loses no command.

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "hal/machine_mailbox.hpp"
#include "hal/scripted_machine.hpp"

namespace tandem::hal {
namespace {

TEST(MachineMailbox, CommandsWaitForTheOwnersExchange) {
  ManualClock clock;
  ScriptedMachine machine("zx200", clock, 2.0);
  MachineMailbox mailbox(machine);
  EXPECT_EQ(mailbox.model_name(), "zx200");
  const CommandId id = mailbox.send(Command{Stop{}});
  EXPECT_TRUE(machine.received().empty()) << "sent before the owner exchanged";
  EXPECT_EQ(mailbox.status(id).state, CommandState::kRunning);
  mailbox.exchange();
  ASSERT_EQ(machine.received().size(), 1u);
  clock.advance(2.5);
  EXPECT_EQ(mailbox.status(id).state, CommandState::kRunning) << "as of the last exchange";
  mailbox.exchange();
  EXPECT_EQ(mailbox.status(id).state, CommandState::kSucceeded);
  EXPECT_EQ(mailbox.status(999).state, CommandState::kRejected);
}

TEST(MachineMailbox, ACancelReachesTheMachine) {
  ManualClock clock;
  ScriptedMachine machine("mst110cr", clock, 5.0);
  MachineMailbox mailbox(machine);
  const CommandId id = mailbox.send(Command{Swing{1.0}});
  mailbox.cancel(id);
  mailbox.exchange();
  EXPECT_EQ(mailbox.status(id).state, CommandState::kCancelled);
}

TEST(MachineMailbox, AnotherThreadLosesNoCommand) {
  ManualClock clock;
  ScriptedMachine machine("zx200", clock, 0.0);
  MachineMailbox mailbox(machine);
  std::atomic<bool> done{false};
  std::thread sender([&] {
    for (int k = 0; k < 5000; ++k) (void)mailbox.send(Command{Stop{}});
    done = true;
  });
  while (!done) mailbox.exchange();
  sender.join();
  mailbox.exchange();
  EXPECT_EQ(machine.received().size(), 5000u);
}

}  // namespace
}  // namespace tandem::hal
