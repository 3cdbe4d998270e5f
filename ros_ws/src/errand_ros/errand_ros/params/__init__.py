"""Node parameters: ``Param``, ``declare`` and ``build`` (descriptors), and each node's table
(``PARAMS``) and the frozen config it is read into once (``<node>_params``).
"""
