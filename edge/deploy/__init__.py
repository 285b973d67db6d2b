"""Model deployment on the appliance: a versioned store, the active model, rollback.

``tomato-edge model install`` copies a verified, checked artefact into the store
under the state directory (:mod:`edge.deploy.store`); ``activate`` and
``rollback`` switch the one small ``active.json``; the running service loads it on
``systemctl reload`` and rolls a new model that faults back by itself
(:mod:`edge.deploy.source`). Nothing here is imported by ``tomato-edge run``
unless it runs from a config (the demo uses the shipped model).
"""
