"""An example currigen plug-in: the ``stepping-stones`` teacher, the ``example-local`` provider
and the ``function`` domain (function matching by GP trees through the generic MAP-Elites)."""
