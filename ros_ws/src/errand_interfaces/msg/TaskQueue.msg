# Every task the task queue knows, in order of acceptance.
std_msgs/Header header
Task[] tasks
