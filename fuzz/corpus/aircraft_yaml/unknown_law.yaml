law: neural
