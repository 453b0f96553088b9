description: base missing
base: no_such_base.yaml
