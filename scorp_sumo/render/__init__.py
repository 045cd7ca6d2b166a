"""Pictures of closed-loop episodes (`scorp render`) and of training runs (`scorp plot`)."""
