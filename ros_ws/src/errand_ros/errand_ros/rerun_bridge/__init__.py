"""The Rerun bridge's logging (topic_logger), its shipped layout (blueprint) and the decision
view's reasons (decision_reasons): the live bridge (rerun_node) and ``errand rerun`` share them.
"""
