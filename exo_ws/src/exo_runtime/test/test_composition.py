"""The in-process hand-off (exo_runtime.composition): composed nodes get the publisher's own
message objects synchronously, nothing twice, and DDS still serves the other subscribers."""
import time

import pytest

rclpy = pytest.importorskip("rclpy")

from std_msgs.msg import String  # noqa: E402

from exo_runtime.composition import ExoNode, LocalBus, current_bus  # noqa: E402


class Talker(ExoNode):
    def __init__(self):
        super().__init__("talker")
        self.pub = self.create_publisher(String, "chat", 10)


class Listener(ExoNode):
    def __init__(self):
        super().__init__("listener")
        self.got, self.other = [], []
        self.create_subscription(String, "chat", self.got.append, 10)
        self.create_subscription(String, "outside", self.other.append, 10)


@pytest.fixture()
def ros():
    rclpy.init()
    yield
    rclpy.try_shutdown()


def test_local_delivery_is_the_same_object_and_dds_serves_the_rest(ros):
    bus = LocalBus().activate()
    try:
        talker, listener = Talker(), Listener()
        how = bus.finalize()
        assert how == {"/chat": "local", "/outside": "dds"}
        msg = String(data="hello")
        talker.pub.publish(msg)
        assert listener.got == [msg] and listener.got[0] is msg  # synchronous, the object itself
        # an external subscriber (a plain node: DDS) receives it too, the listener not twice
        plain = rclpy.create_node("plain")
        seen = []
        plain.create_subscription(String, "chat", seen.append, 10)
        outside = plain.create_publisher(String, "outside", 10)
        ex = rclpy.executors.SingleThreadedExecutor()
        for n in (talker, listener, plain):
            ex.add_node(n)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not (seen and listener.other):
            talker.pub.publish(String(data="again"))
            outside.publish(String(data="from outside"))
            ex.spin_once(timeout_sec=0.05)
        assert seen and seen[0].data == "again"
        assert listener.other and listener.other[0].data == "from outside"  # a DDS topic of the process
        assert all(m.data in ("hello", "again") for m in listener.got)
        assert len([m for m in listener.got if m.data == "hello"]) == 1
        assert bus.delivered == len(listener.got)
        for n in (talker, listener, plain):
            n.destroy_node()
    finally:
        bus.deactivate()
    assert current_bus() is None


def test_without_a_bus_nodes_are_plain_rclpy_nodes(ros):
    talker = Talker()
    assert type(talker.pub).__name__ == "Publisher"
    talker.destroy_node()


def test_mismatched_types_on_one_topic_are_refused(ros):
    from std_msgs.msg import Int32

    bus = LocalBus().activate()
    try:
        node = ExoNode("mixed")
        node.create_publisher(String, "t", 10)
        with pytest.raises(TypeError, match="/t"):
            node.create_subscription(Int32, "t", lambda m: None, 10)
        node.destroy_node()
    finally:
        bus.deactivate()


def test_now_s_is_the_ros_clock_with_and_without_simulated_time():
    """`ExoNode.now_s` reads the system clock directly unless ROS time is overridden (use_sim_time):
    then it is the override, as `get_clock().now()`."""
    import rclpy
    from rclpy.time import Time

    from exo_runtime.composition import ExoNode

    rclpy.init()
    try:
        node = ExoNode("now_s_probe")
        a = node.get_clock().now().nanoseconds * 1e-9
        t = node.now_s()
        b = node.get_clock().now().nanoseconds * 1e-9
        assert a <= t <= b + 1e-6
        clock = node.get_clock()
        clock._set_ros_time_is_active(True)
        clock.set_ros_time_override(Time(seconds=12, nanoseconds=500_000_000, clock_type=clock.clock_type))
        assert node.now_s() == 12.5
        node.destroy_node()
    finally:
        rclpy.try_shutdown()


def test_subscriber_nodes_names_the_bus_subscribers_that_dds_does_not_see(ros):
    """Composed, a subscription served by the bus has no DDS endpoint: `subscriber_nodes` still names
    its node (what sim_human's `wait_for_nodes` waits for); a DDS subscription of another node is
    named through the graph."""
    from exo_runtime.composition import subscriber_nodes

    bus = LocalBus().activate()
    try:
        talker, listener = Talker(), Listener()
        bus.finalize()
        assert subscriber_nodes(talker, "chat") == {"listener"}
        plain = rclpy.create_node("plain_listener")
        plain.create_subscription(String, "chat", lambda m: None, 10)
        deadline = time.monotonic() + 10
        while "plain_listener" not in subscriber_nodes(talker, "chat") and time.monotonic() < deadline:
            time.sleep(0.05)
        assert subscriber_nodes(talker, "chat") == {"listener", "plain_listener"}
        for n in (talker, listener, plain):
            n.destroy_node()
    finally:
        bus.deactivate()
