#!/usr/bin/python3
"""ros_pair_probe: the listening side of ros_pair (tests/ros/ros_pair_test.py), run with Debian's /usr/bin/python3
(rospy). Waits for the master of ROS_MASTER_URI, records /tf (world -> object), agent{1,2}/odom, /diagnostics and the
simulator's /tandem_ros_sim/world_from_odom2, and from --joy-after-s seconds (negative: never) after the first tf on
publishes a sensor_msgs/Joy at 20 Hz (axes[0] = left = 1: c_obj =
(0, 1)), plus one reading with an axis out of range; writes what it saw as CSV lines into --out, flushed line by line
(the test stops it with SIGINT).
usage: ros_pair_probe.py --out DIR [--joy-after-s 0.5]
"""
import argparse
import math
import os
import struct
import sys
import time
import xmlrpc.client

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Joy


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def parse_tf(buff):
    """tf2_msgs/TFMessage (no Python module on Debian): [(stamp, parent, child, x, y, qz, qw)]."""
    out, off = [], 0
    (n,) = struct.unpack_from("<I", buff, off)
    off += 4
    for _ in range(n):
        _, sec, nsec, ln = struct.unpack_from("<IIII", buff, off)
        off += 16
        parent = buff[off:off + ln].decode()
        off += ln
        (ln,) = struct.unpack_from("<I", buff, off)
        off += 4
        child = buff[off:off + ln].decode()
        off += ln
        x, y, _, _, _, qz, qw = struct.unpack_from("<7d", buff, off)
        off += 56
        out.append((float(sec) + 1e-9 * float(nsec), parent, child, x, y, qz, qw))  # as ros::Time::toSec
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--joy-after-s", type=float, default=0.5)
    a = ap.parse_args()
    uri = os.environ["ROS_MASTER_URI"]
    for _ in range(300):
        try:
            xmlrpc.client.ServerProxy(uri).getPid("/ros_pair_probe")
            break
        except OSError:
            time.sleep(0.1)
    rospy.init_node("ros_pair_probe", disable_signals=False)
    files = {k: open(os.path.join(a.out, k + ".csv"), "w", buffering=1) for k in ("tf", "odom1", "odom2", "diag",
                                                                                   "joy")}
    files["tf"].write("recv_s,stamp_s,parent,child,x,y,yaw\n")
    for i in (1, 2):
        files[f"odom{i}"].write("recv_s,stamp_s,x,y,yaw,vx,vy,wz\n")
    files["diag"].write("recv_s,command_source,c_obj_x,c_obj_y,latency_allowance_s,rejected_joystick\n")
    files["joy"].write("wall_s,left,forward\n")
    first_tf = []

    def on_tf(m):
        for stamp, parent, child, x, y, qz, qw in parse_tf(m._buff):
            files["tf"].write(f"{time.time():.6f},{stamp!r},{parent},{child},{x!r},{y!r},"
                              f"{2.0 * math.atan2(qz, qw)!r}\n")
            if not first_tf:
                first_tf.append(time.time())

    def on_odom(i, m):
        p = m.pose.pose
        v = m.twist.twist
        stamp = float(m.header.stamp.secs) + 1e-9 * float(m.header.stamp.nsecs)  # as ros::Time::toSec
        files[f"odom{i}"].write(f"{time.time():.6f},{stamp!r},{p.position.x!r},{p.position.y!r},"
                                f"{yaw_of(p.orientation)!r},{v.linear.x!r},{v.linear.y!r},{v.angular.z!r}\n")

    def on_diag(m):
        for s in m.status:
            if not s.name.startswith("tandem_ros"):
                continue
            v = {k.key: k.value for k in s.values}
            files["diag"].write(f"{time.time():.6f},{v.get('command_source', '')},{v.get('c_obj_x', '')},"
                                f"{v.get('c_obj_y', '')},{v.get('latency_allowance_s', '')},"
                                f"{v.get('rejected_joystick', '')}\n")

    rospy.Subscriber("/tf", rospy.AnyMsg, on_tf, queue_size=100)
    rospy.Subscriber("/agent1/odom", Odometry, lambda m: on_odom(1, m), queue_size=100)
    rospy.Subscriber("/agent2/odom", Odometry, lambda m: on_odom(2, m), queue_size=100)
    rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=10)
    joy = rospy.Publisher("/joy", Joy, queue_size=10)
    rate = rospy.Rate(20)
    sent_bad, have_w2 = False, False
    while not rospy.is_shutdown():
        if not have_w2 and rospy.has_param("/tandem_ros_sim/world_from_odom2"):
            have_w2 = True
            w2 = rospy.get_param("/tandem_ros_sim/world_from_odom2")
            with open(os.path.join(a.out, "world_from_odom2.txt"), "w") as f:
                f.write(" ".join(repr(float(v)) for v in w2) + "\n")
        if a.joy_after_s >= 0.0 and first_tf and time.time() >= first_tf[0] + a.joy_after_s:
            m = Joy()
            m.header.stamp = rospy.Time.now()
            m.axes = [1.0, 0.0]  # the node's ~joy_axis_left 0, ~joy_axis_forward 1: stick full left
            joy.publish(m)
            files["joy"].write(f"{time.time():.6f},1.0,0.0\n")
            if not sent_bad:
                sent_bad = True
                m.axes = [0.0, 2.0]  # out of [-1, 1]: rejected and counted
                joy.publish(m)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break
    return 0


if __name__ == "__main__":
    sys.exit(main())
