"""QoS choices: the profiles, and the matching they are chosen for, over real loopback DDS."""

from __future__ import annotations

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, ReliabilityPolicy
from std_msgs.msg import String

from executive.ros import qos
from tests.executive.ros.conftest import spin_until


def test_profiles() -> None:
    assert qos.sensor_qos().reliability == ReliabilityPolicy.BEST_EFFORT
    assert qos.map_input_qos().durability == DurabilityPolicy.TRANSIENT_LOCAL
    assert qos.latched_state_qos().depth == 1
    assert qos.command_qos().reliability == ReliabilityPolicy.RELIABLE
    assert qos.describe(qos.latched_state_qos()) == "reliable, transient_local, keep_last(1)"
    # Target reports and the mission report: a late subscriber gets the recent ones, not just the last.
    assert qos.describe(qos.report_qos()) == "reliable, transient_local, keep_last(20)"


def test_best_effort_sensor_subscriber_hears_a_reliable_publisher(ros_context: Context) -> None:
    node = rclpy.create_node("qos_sensor", context=ros_context)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    got: list[str] = []
    node.create_subscription(String, "/qos_test/sensor", lambda m: got.append(m.data), qos.sensor_qos())
    pub = node.create_publisher(String, "/qos_test/sensor", qos.bridge_sensor_qos())
    assert spin_until(executor, lambda: pub.get_subscription_count() > 0)

    def publish_and_check() -> bool:
        pub.publish(String(data="scan"))
        return bool(got)

    assert spin_until(executor, publish_and_check)
    executor.shutdown()
    node.destroy_node()


def test_latched_state_reaches_a_late_subscriber(ros_context: Context) -> None:
    node = rclpy.create_node("qos_latched", context=ros_context)
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    pub = node.create_publisher(String, "/qos_test/status", qos.latched_state_qos())
    pub.publish(String(data="first"))
    pub.publish(String(data="latest"))
    got: list[str] = []
    node.create_subscription(
        String, "/qos_test/status", lambda m: got.append(m.data), qos.latched_state_qos()
    )
    assert spin_until(executor, lambda: bool(got))
    assert got == ["latest"]
    executor.shutdown()
    node.destroy_node()
