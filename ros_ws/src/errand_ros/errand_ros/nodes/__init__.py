"""The graph's nodes, one per file (``*_node.py``: a Node subclass and its ``main``), and the
parts that only one node uses (sim_outputs: sim_node's; robot_view and smoothed_client:
policy_node's). No node imports another.
"""
